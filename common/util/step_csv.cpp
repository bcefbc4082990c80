// SPDX-License-Identifier: MIT
#include "util/step_csv.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace flightsim::util {

void cut_step_csv(const std::filesystem::path& file, std::int64_t first_step_to_drop) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot resume " + file.string() + ": the file is missing");
  std::string header, line, kept;
  if (!std::getline(in, header)) throw std::runtime_error("cannot resume " + file.string() + ": the file is empty");
  kept = header + '\n';
  std::int64_t expected = -1, line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    std::int64_t step = 0;
    const auto [end, ec] = std::from_chars(line.data(), line.data() + line.size(), step);
    if (ec != std::errc{} || end == line.data() + line.size() || *end != ',')
      throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": expected a step number first, found '" +
                               line.substr(0, 20) + "'");
    if (step >= first_step_to_drop) break;
    if (expected >= 0 && step != expected + 1)
      throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": step " + std::to_string(step) +
                               " follows step " + std::to_string(expected));
    expected = step;
    kept += line + '\n';
  }
  if (first_step_to_drop > 0 && expected < first_step_to_drop - 1)
    throw std::runtime_error("cannot resume " + file.string() + " at step " + std::to_string(first_step_to_drop) +
                             ": its last row is step " + std::to_string(expected));
  in.close();
  const std::filesystem::path tmp = file.string() + ".cut";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << kept;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

void put_csv_field(std::ostream& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, ",%.17g", v);
  out << buf;
}

}  // namespace flightsim::util
