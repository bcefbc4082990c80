// SPDX-License-Identifier: MIT
#include "flight/airframe_loads_csv.hpp"

#include "mesh_naming/naming.hpp"
#include "util/step_csv.hpp"

#include <stdexcept>

namespace flightsim::solver {

std::string airframe_part_name(std::string_view patch) {
  const std::string_view body = mesh_naming::body_wall_name;
  if (patch == body) return "airframe";
  if (patch.substr(0, body.size()) == body && patch.size() > body.size() + 1 && patch[body.size()] == '_')
    return std::string(patch.substr(body.size() + 1));
  return std::string(patch);
}

AirframeLoadsCsv::AirframeLoadsCsv(const std::filesystem::path& file, const std::vector<std::string>& parts, Mode mode)
    : out_(file, mode == Mode::append ? std::ios::app : std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot write " + file.string());
  if (mode == Mode::append) return;
  out_ << "step,time_s";
  for (const std::string& p : parts)
    out_ << ',' << p << "_fx_body_n," << p << "_fy_body_n," << p << "_fz_body_n," << p << "_mx_body_nm," << p
         << "_my_body_nm," << p << "_mz_body_nm";
  out_ << '\n';
}

void AirframeLoadsCsv::write(std::int64_t step, double time_s, std::span<const double> loads) {
  out_ << step;
  util::put_csv_field(out_, time_s);
  for (const double v : loads) util::put_csv_field(out_, v);
  out_ << '\n' << std::flush;
}

}  // namespace flightsim::solver
