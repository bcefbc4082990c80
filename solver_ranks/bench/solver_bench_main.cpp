// SPDX-License-Identifier: MIT
// solver_bench (`flightsim bench solver`, DESIGN §6): cell-stage updates per second per core of
// limited second-order Roe/MUSCL residual plus update, at 1 rank (this process, serial solver)
// and at 2 ranks (mpirun of this program with --worker), parallel efficiency and memory per
// cell. Progress on stderr, one JSON line last on stdout. CPU time per rank is the clock: the
// machine is shared, and time spent waiting in MPI is CPU time too, so it counts against
// parallel efficiency.
#include "io/checkpoint.hpp"
#include "kuhn_box.hpp"
#include "mesh/gmsh_reader.hpp"
#include "mesh/mesh_builder.hpp"
#include "parallel/distribute.hpp"
#include "time/flow_solver.hpp"

#include <CLI/CLI.hpp>
#include <mpi.h>

#include <array>
#include <filesystem>
#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <malloc.h>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace fs = flightsim::solver;

namespace {

struct Options {
  std::string mesh;
  bool quick = false;
  bool worker = false;
  int n = 44;  // 44^3 * 6 = 511 k tetrahedra
  int steps = 4;  // enough that one slow moment of a shared machine does not set the figure
  int inner = 5;
  std::string mpirun = MPIEXEC_EXECUTABLE_PATH;
  double dt = 0.05;          // physical step of the inner-solver comparison (acoustic CFL about 3 on the box)
  double lusgs_cfl = fs::DualTimeParams::lusgs_default_cfl;
  double lusgs_omega = fs::DualTimeParams{}.lusgs_omega;
  bool inner_only = false;
  bool node_gradients = false;  // least-squares gradients over node neighbours
  std::string reconstruction = "limited";  // limited | unlimited | first_order
};

fs::SchemeParams scheme_of(const Options& o) {
  fs::SchemeParams s;
  if (o.node_gradients) s.gradients = fs::GradientScheme::least_squares_nodes;
  if (o.reconstruction == "unlimited") s.reconstruction = fs::Reconstruction::unlimited;
  if (o.reconstruction == "first_order") s.reconstruction = fs::Reconstruction::first_order;
  return s;
}

double cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
double wall_s() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
double rss_bytes() {
  std::ifstream f("/proc/self/statm");
  long pages = 0, resident = 0;
  f >> pages >> resident;
  return static_cast<double>(resident) * 4096.0;
}
double load_average() {
  std::ifstream f("/proc/loadavg");
  double l = 0.0;
  f >> l;
  return l;
}

fs::Mesh make_mesh(const Options& o) {
  if (!o.mesh.empty()) return fs::load_gmsh_mesh(o.mesh);
  return fs::build_mesh(fs::bench::kuhn_box(o.n));
}

// A smooth pulse in a uniform stream: limiter and Roe dissipation both do real work.
fs::Primitive initial(double x, double y, double z) {
  const double r2 = (x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5) + (z - 0.5) * (z - 0.5);
  return {1.0 + 0.3 * std::exp(-30 * r2), 0.3, 0.1, 0.0, 1.0 / 1.4 + 0.3 * std::exp(-30 * r2)};
}

struct Timing {
  double cpu = 0, wall = 0, updates = 0, rss = 0;
  std::uint64_t state_hash = 0;  // FNV-1a of the final state's bits: any change of a result changes it
};

// One rank's checkpoint of the solver's state (io/checkpoint.hpp): written, then read back and
// checked, in a temporary folder (the page cache warm, as a flight's own checkpoints find it).
struct CheckpointTiming {
  double bytes = 0, write_s = 0, read_s = 0;
};

CheckpointTiming time_checkpoint(const fs::FlowSolver& s, const fs::Mesh& mesh) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("flightsim-solver-bench-" + std::to_string(getpid()));
  const fs::CheckpointIdentity id{.mesh_fingerprint = mesh.n_cells(), .partition_hash = 0, .ranks = 1, .rank = 0};
  CheckpointTiming t;
  const double w0 = wall_s();
  fs::write_checkpoint(dir, id, s, 0.0);
  t.write_s = wall_s() - w0;
  t.bytes = static_cast<double>(std::filesystem::file_size(fs::checkpoint_file(dir, 0)));
  const double r0 = wall_s();
  const fs::CheckpointData d = fs::load_checkpoint(dir, id, mesh);
  t.read_s = wall_s() - r0;
  if (d.q.c[0].empty()) throw std::runtime_error("the checkpoint read back holds no flow");
  std::filesystem::remove_all(dir);
  return t;
}

Timing time_solver(fs::FlowSolver& s, const Options& o, std::uint64_t cells) {
  s.set_pose({});
  s.set_state(initial);
  (void)s.advance(0.01, {});  // warm-up: first touch of every work array
  const double c0 = cpu_s(), w0 = wall_s();
  for (int n = 0; n < o.steps; ++n) (void)s.advance(0.01, {});
  Timing t{cpu_s() - c0, wall_s() - w0, static_cast<double>(cells) * 2.0 * o.inner * o.steps, 0};
  t.state_hash = 14695981039346656037ull;
  for (const auto& c : s.conserved().c)
    for (fs::CellIdx i = 0; i < s.mesh().n_owned; ++i) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &c[i], sizeof bits);
      t.state_hash = (t.state_hash ^ bits) * 1099511628211ull;
    }
  return t;
}

const fs::DualTimeParams time_params(const Options& o) { return {.cfl = 2.5, .max_inner = o.inner, .tolerance = 0.0}; }
const fs::BoundaryData bc{{1.0, 0.3, 0.1, 0.0, 1.0 / 1.4}};

// The inner solvers side by side: from the same state (after one converged step), the CPU time of
// one physical step (BDF2) whose inner iterations stop at a residual drop of 1e-1, 1e-2, 1e-3.
struct InnerRun {
  int iterations = 0;
  int krylov_vectors = 0;
  double drop = 0, cpu = 0;
};
// One step from `start`'s state with inner iterations that stop at a drop of `target`.
InnerRun time_inner(const fs::Mesh& mesh, const fs::SchemeParams& scheme, const fs::FlowSolver& start, fs::DualTimeParams p,
                    double dt, double target) {
  p.tolerance = target;
  fs::FlowSolver timed(mesh, scheme, p, bc);
  timed.restore(std::span<const fs::RigidPose>(&start.pose(), 1), start.steps(), start.conserved(), start.previous(),
                start.swept_volumes());
  const double c0 = cpu_s();
  const fs::InnerStats st = timed.advance(dt, {});
  return {st.iterations, st.krylov_vectors, st.residual_last / st.residual_first, cpu_s() - c0};
}

std::string inner_json(const fs::Mesh& mesh, const Options& o) {
  std::ostringstream js;
  js << "{";
  const char* sep = "";
  // Newton-Krylov only for a differentiable residual: limited, its Newton steps hardly pay
  // (solver_ranks/README.md, "Inner solvers"), and it would take minutes here.
  struct Setting {
    fs::InnerScheme scheme;
    int multigrid_levels;
    const char* name;
  };
  std::vector<Setting> settings{{fs::InnerScheme::rk2, 0, "rk2"},
                                {fs::InnerScheme::lusgs, 0, "lusgs"},
                                {fs::InnerScheme::lusgs, 1, "lusgs_multigrid_1"}};
  if (o.reconstruction != "limited") settings.push_back({fs::InnerScheme::newton_krylov, 0, "newton_krylov"});
  for (const auto& [scheme, levels, name] : settings) {
    const bool implicit = scheme != fs::InnerScheme::rk2;
    fs::DualTimeParams p{.inner = scheme, .cfl = implicit ? o.lusgs_cfl : 2.5, .max_inner = 400, .multigrid_levels = levels};
    p.lusgs_omega = o.lusgs_omega;
    js << sep << "\"" << name << "\": {\"cfl\": " << p.cfl;
    fs::DualTimeParams warm = p;
    warm.tolerance = 1e-3;
    fs::FlowSolver start(mesh, scheme_of(o), warm, bc);
    start.set_pose({});
    start.set_state(initial);
    (void)start.advance(o.dt, {});  // a converged first step, so the timed one is BDF2
    for (const double target : {1e-1, 1e-2, 1e-3}) {
      const InnerRun r = time_inner(mesh, scheme_of(o), start, p, o.dt, target);
      std::fprintf(stderr, "solver_bench: %s to a drop of %.0e: %d iterations (%d Krylov vectors), %.2f s, drop %.2e\n",
                   name, target, r.iterations, r.krylov_vectors, r.cpu, r.drop);
      char buf[200];
      std::snprintf(buf, sizeof buf, ", \"drop_%.0e\": {\"iterations\": %d, \"cpu_s\": %.3f, \"orders_per_s\": %.3f}",
                    target, r.iterations, r.cpu, -std::log10(r.drop) / r.cpu);
      js << buf;
    }
    js << "}";
    sep = ", ";
  }
  js << ", \"dt\": " << o.dt << "}";
  return js.str();
}

// Under mpirun: prints "cells updates cpu_sum cpu_max wall rss_max_per_owned_cell" on rank 0.
int worker(const Options& o) {
  MPI_Init(nullptr, nullptr);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const double rss0 = rss_bytes();
  std::unique_ptr<fs::RankMesh> rm;
  std::uint64_t cells = 0;
  {
    const fs::Mesh global = make_mesh(o);
    cells = global.n_cells();
    rm = std::make_unique<fs::RankMesh>(fs::distribute_mesh(global, MPI_COMM_WORLD, fs::halo_depth_for(scheme_of(o))));
  }
  malloc_trim(0);
  fs::FlowSolver s(rm->mesh, scheme_of(o), time_params(o), bc, rm->exchange.get());
  MPI_Barrier(MPI_COMM_WORLD);
  Timing t = time_solver(s, o, rm->mesh.n_owned);
  const double per_cell = (rss_bytes() - rss0) / rm->mesh.n_owned;
  double mine[3] = {t.cpu, t.updates, per_cell}, sum[3] = {}, max[3] = {};
  MPI_Reduce(mine, sum, 3, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  MPI_Reduce(mine, max, 3, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
  if (rank == 0)
    std::printf("%llu %.17g %.17g %.17g %.17g %.17g\n", static_cast<unsigned long long>(cells), sum[1], sum[0], max[0],
                t.wall, max[2]);
  MPI_Finalize();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"solver_bench: flow solver throughput at 1 and 2 ranks (flightsim bench solver)"};
  Options o;
  app.add_option("--mesh", o.mesh, "time this Gmsh mesh (physical surfaces wall*/farfield*) instead of the Kuhn box");
  app.add_flag("--quick", o.quick, "small mesh, for smoke checks");
  app.add_flag("--worker", o.worker, "internal: one rank of the parallel run");
  app.add_option("--box", o.n, "Kuhn box of 6 n^3 tetrahedra (default 44: 511 k)");
  app.add_option("--steps", o.steps, "timed physical steps");
  app.add_option("--inner", o.inner, "inner iterations per step (2 stages each)");
  app.add_option("--mpirun", o.mpirun, "mpirun for the 2-rank run");
  app.add_option("--dt", o.dt, "physical step of the inner-solver comparison");
  app.add_option("--lusgs-cfl", o.lusgs_cfl, "pseudo-time CFL of LU-SGS in the comparison");
  app.add_option("--lusgs-omega", o.lusgs_omega, "LU-SGS spectral radius factor in the comparison");
  app.add_flag("--inner-only", o.inner_only, "only the inner-solver comparison (1 rank)");
  app.add_flag("--node-gradients", o.node_gradients, "least-squares gradients over node neighbours (least_squares_nodes)");
  app.add_option("--reconstruction", o.reconstruction, "MUSCL reconstruction")
      ->check(CLI::IsMember({"limited", "unlimited", "first_order"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (o.quick) o.n = std::min(o.n, 16), o.inner = std::min(o.inner, 3), o.steps = std::min(o.steps, 2);
  try {
    if (o.worker) return worker(o);
    if (o.inner_only) {
      std::printf("{\"inner_solvers\": %s}\n", inner_json(make_mesh(o), o).c_str());
      return 0;
    }

    std::fprintf(stderr, "solver_bench: building the mesh (%s)\n", o.mesh.empty() ? "Kuhn box" : o.mesh.c_str());
    const double rss0 = rss_bytes();
    Timing one;
    CheckpointTiming checkpoint;
    std::string inner;
    std::uint64_t cells = 0;
    {
      const fs::Mesh mesh = make_mesh(o);
      cells = mesh.n_cells();
      malloc_trim(0);
      fs::FlowSolver s(mesh, {}, time_params(o), bc);
      std::fprintf(stderr, "solver_bench: %llu cells, 1 rank, %d steps x %d inner iterations\n",
                   static_cast<unsigned long long>(cells), o.steps, o.inner);
      one = time_solver(s, o, cells);
      one.rss = rss_bytes() - rss0;
      checkpoint = time_checkpoint(s, mesh);
      inner = inner_json(mesh, o);
    }
    const double rate1 = one.updates / one.cpu;
    std::fprintf(stderr, "solver_bench: 1 rank %.3g updates/s (cpu %.2f s, wall %.2f s); 2 ranks next\n", rate1, one.cpu,
                 one.wall);

    // The same binary as this process, whatever path the caller used.
    const std::string exe = std::filesystem::read_symlink("/proc/self/exe").string();
    std::ostringstream cmd;
    // yield_when_idle: on a shared, oversubscribed machine a rank waiting for its neighbour
    // gives the core away instead of spinning (which would count as its CPU time).
    cmd << "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none "
           "OMPI_MCA_mpi_yield_when_idle=1 '"
        << o.mpirun << "' -np 2 --oversubscribe --bind-to none '" << exe << "' --worker --box " << o.n << " --steps "
        << o.steps << " --inner " << o.inner;
    if (!o.mesh.empty()) cmd << " --mesh '" << o.mesh << "'";
    if (o.node_gradients) cmd << " --node-gradients";
    cmd << " --reconstruction " << o.reconstruction;
    const std::string c = cmd.str();
    FILE* p = popen(c.c_str(), "r");
    if (!p) throw std::runtime_error("cannot start " + o.mpirun);
    unsigned long long cells2 = 0;
    double upd2 = 0, cpu_sum = 0, cpu_max = 0, wall2 = 0, per_cell2 = 0;
    const int got = std::fscanf(p, "%llu %lf %lf %lf %lf %lf", &cells2, &upd2, &cpu_sum, &cpu_max, &wall2, &per_cell2);
    if (pclose(p) != 0 || got != 6) throw std::runtime_error("the 2-rank run failed: " + c);
    const double rate2 = upd2 / cpu_sum;  // per core: each rank is one process on one core
    std::fprintf(stderr, "solver_bench: 2 ranks %.3g updates/s per core (cpu max %.2f s, wall %.2f s)\n", rate2, cpu_max,
                 wall2);
    std::printf(
        "{\"cells\": %llu, \"ranks_tested\": [1, 2], \"updates_per_s_per_core_1rank\": %.4g, "
        "\"updates_per_s_per_core_2rank\": %.4g, \"parallel_efficiency_2rank\": %.4f, \"bytes_per_cell\": %.0f, "
        "\"bytes_per_owned_cell_2rank\": %.0f, \"wall_s_1rank\": %.3f, \"wall_s_2rank\": %.3f, "
        "\"speedup_wall_2rank\": %.3f, \"checkpoint_bytes_per_cell\": %.1f, \"checkpoint_write_s\": %.4f, "
        "\"checkpoint_read_s\": %.4f, \"state_hash_1rank\": \"%016llx\", \"inner_solvers\": %s, \"load_average\": %.2f, \"mesh\": \"%s\"}\n",
        static_cast<unsigned long long>(cells), rate1, rate2, rate2 / rate1, one.rss / static_cast<double>(cells),
        per_cell2, one.wall, wall2, one.wall / wall2, checkpoint.bytes / static_cast<double>(cells), checkpoint.write_s,
        checkpoint.read_s, static_cast<unsigned long long>(one.state_hash), inner.c_str(), load_average(), o.mesh.empty() ? "kuhn_box" : o.mesh.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "solver_bench: %s\n", e.what());
    return 1;
  }
}
