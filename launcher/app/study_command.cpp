// SPDX-License-Identifier: MIT
#include "study_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>

#include "bus/reader.hpp"
#include "json_writer.hpp"
#include "process_group.hpp"
#include "run_command.hpp"
#include "program_lookup.hpp"
#include "run_folder.hpp"
#include "stop_signals.hpp"
#include "study_plan.hpp"

namespace flightsim::launcher {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

void say(const std::string& text) { std::fprintf(stderr, "flightsim study: %s\n", text.c_str()); }

struct PlannedCase {
  StudyCase c;
  double sim_s = 0.0;
  double dt_s = 0.0;
  int domain_id = 0;
  std::string status;     // completed | failed | not_run
  std::string outcome;
  double wall_s = 0.0;
};

struct PlannedStudy {
  std::string id;
  fs::path folder;
  std::vector<PlannedCase> cases;
};

std::string clock_text(double s) {
  const long long t = static_cast<long long>(s + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", t / 3600, t / 60 % 60, t % 60);
  return text;
}

void write_cases_json(const PlannedStudy& study) {
  std::string text = "{\"study\": " + JsonObject::quote(study.id) + ", \"cases\": [";
  for (std::size_t i = 0; i < study.cases.size(); ++i) {
    const PlannedCase& p = study.cases[i];
    JsonObject o;
    o.add("name", p.c.name).add("file", p.c.file.string()).add("status", p.status).add("outcome", p.outcome)
        .add("sim_s", p.sim_s).add("wall_s", p.wall_s);
    text += (i ? ",\n  " : "\n  ") + o.str();
  }
  text += "\n]}\n";
  const fs::path tmp = study.folder / "cases.json.tmp";
  std::ofstream(tmp) << text;
  fs::rename(tmp, study.folder / "cases.json");
}

std::string source_commit() {
  std::string out;
  if (FILE* p = ::popen("git -C '" FLIGHTSIM_SOURCE_DIR "' rev-parse --short HEAD 2>/dev/null", "r")) {
    char buf[64];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    ::pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

std::string today() {
  const std::time_t now = std::time(nullptr);
  char text[16];
  std::strftime(text, sizeof text, "%Y-%m-%d", std::gmtime(&now));
  return text;
}

// Every check before anything runs: study names, case patterns, every case file as it would
// be flown, the folders. Returns the plan, or nullopt after printing every issue.
std::optional<std::vector<PlannedStudy>> plan(const StudyOptions& options) {
  const fs::path studies_dir = fs::path(FLIGHTSIM_SOURCE_DIR) / "configs" / "studies";
  std::vector<std::string> ids = options.study == "all" ? study_names() : std::vector<std::string>{options.study};
  const fs::path base = fs::absolute(options.out_dir.empty() ? fs::path("runs") / "studies" : options.out_dir);
  std::vector<PlannedStudy> out;
  bool ok = true;
  for (const std::string& id : ids) {
    PlannedStudy study{id, options.study == "all" || options.out_dir.empty() ? base / id : base, {}};
    std::vector<StudyCase> cases;
    try {
      cases = study_cases(studies_dir, id, options.cases);
    } catch (const std::invalid_argument& e) {
      say(e.what());
      return std::nullopt;  // an unknown study or an empty pattern: nothing else is worth checking
    }
    for (const StudyCase& c : cases) {
      try {
        const scenario::Scenario s = scenario::load_scenario(c.file, options.load);
        if (const std::string issue = rank_count_issue(s.solver.ranks, options.oversubscribe); !issue.empty()) {
          say(c.file.string() + ": " + issue);
          ok = false;
        }
        study.cases.push_back(
            {c, static_cast<double>(s.time.steps) * s.time.dt_s, s.time.dt_s, s.bus.domain_id, "not_run", "", 0.0});
      } catch (const scenario::ScenarioError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        ok = false;
      }
    }
    if (!options.resume && fs::exists(study.folder) && !fs::is_empty(study.folder)) {
      say("study folder " + study.folder.string() + " already holds a study; --resume flies only its missing "
          "cases (and rebuilds its report), or choose another --out");
      ok = false;
    }
    out.push_back(std::move(study));
  }
  if (!ok) return std::nullopt;
  return out;
}

// A failed or cut-off case's folder is kept beside the new attempt, never overwritten.
void set_aside(const fs::path& case_dir) {
  for (int k = 1;; ++k) {
    const fs::path aside = case_dir.string() + ".attempt-" + std::to_string(k);
    if (!fs::exists(aside)) {
      fs::rename(case_dir, aside);
      say("kept the earlier attempt as " + aside.string());
      return;
    }
  }
}

}  // namespace

int study_command(const StudyOptions& options) {
  StopSignals stop;
  const auto planned = plan(options);
  if (!planned) return 2;
  std::vector<PlannedStudy> studies = *planned;

  double sim_left = 0.0;
  int total = 0;
  for (PlannedStudy& study : studies) {
    for (PlannedCase& p : study.cases) {
      const CaseRecord earlier = read_case(study.folder / p.c.name);  // without --resume the folder is new
      p.outcome = earlier.outcome;
      p.status = p.outcome == "completed" ? "completed" : "not_run";
      if (p.status == "completed") p.wall_s = earlier.wall_s;
      if (p.status != "completed") sim_left += p.sim_s;
      ++total;
    }
  }
  const bool tty = isatty(STDERR_FILENO) != 0;
  double wall_done = 0.0, sim_done = 0.0;
  int index = 0, failed = 0;
  for (PlannedStudy& study : studies) {
    fs::create_directories(study.folder / "logs");
    for (PlannedCase& p : study.cases) {
      ++index;
      const fs::path case_dir = study.folder / p.c.name;
      if (p.status == "completed") {
        say("case " + std::to_string(index) + "/" + std::to_string(total) + " " + p.c.name + ": completed earlier, kept");
        continue;
      }
      if (stop.requested()) break;
      if (fs::exists(case_dir)) set_aside(case_dir);
      const std::string run_id = "study" + study.id + "-" + std::to_string(::getpid()) + "-" + std::to_string(index);
      std::vector<std::string> argv = {sibling_executable("flightsim").string(), "run", p.c.file.string(), "--out",
                                       case_dir.string(), "--run-id", run_id, "--quiet"};
      if (!options.load.tier.empty()) argv.insert(argv.end(), {"--tier", options.load.tier});
      for (const auto& set : options.load.sets) argv.insert(argv.end(), {"--set", set});
      if (options.oversubscribe) argv.push_back("--oversubscribe");
      ProcessGroup group(std::chrono::seconds(60));  // a run closes its recording and video
      const auto started = Clock::now();
      group.start({p.c.name, argv, study.folder / "logs" / (p.c.name + ".out"), {}});
      // The case's progress as the launcher sees it: dynamics_svc's status on the run's partition.
      bus::Participant participant({p.domain_id, run_id, "flightsim-study"});
      bus::Reader<msg::Status> status(participant);
      std::int64_t step = 0;
      std::optional<ProcessExit> exited;
      auto last_shown = Clock::time_point{};
      while (!(exited = group.wait_any(std::chrono::milliseconds(500), stop.fd()))) {
        if (stop.requested()) {
          for (auto& e : group.stop_all()) exited = e;
          break;
        }
        while (auto st = status.pop(std::chrono::milliseconds(0))) {
          if (st->who() == "dynamics_svc") step = std::max<std::int64_t>(step, st->last_step());
        }
        if (options.quiet || Clock::now() - last_shown < std::chrono::seconds(tty ? 1 : 30)) continue;
        last_shown = Clock::now();
        const double wall_case = std::chrono::duration<double>(Clock::now() - started).count();
        const double sim_case = static_cast<double>(step) * p.dt_s;
        const auto eta = study_eta_s(wall_done + wall_case, sim_done + sim_case, sim_left - sim_case);
        char line[512];
        std::snprintf(line, sizeof line, "study %s  case %d/%d %s  t = %.2f/%.4g s  %s elapsed  ETA %s",
                      study.id.c_str(), index, total, p.c.name.c_str(), sim_case, p.sim_s, clock_text(wall_case).c_str(),
                      eta ? clock_text(*eta).c_str() : "-");
        if (tty) std::fprintf(stderr, "\r%s\033[K", line); else std::fprintf(stderr, "%s\n", line);
      }
      if (tty && !options.quiet) std::fputc('\n', stderr);
      p.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
      wall_done += p.wall_s;
      sim_done += p.sim_s;
      sim_left -= p.sim_s;
      p.outcome = read_case(case_dir).outcome;
      if (p.outcome == "not_run" || p.outcome == "incomplete") {
        p.outcome = "failed: " + (exited ? describe(*exited).substr(0, describe(*exited).find('\n')) : "no exit status");
      }
      p.status = p.outcome == "completed" ? "completed" : "failed";
      if (p.status == "failed") ++failed;
      char done[128];
      std::snprintf(done, sizeof done, " in %.0f s", p.wall_s);
      say("case " + std::to_string(index) + "/" + std::to_string(total) + " " + p.c.name + ": " + p.outcome + done);
      write_cases_json(study);
      if (stop.requested()) break;
    }
    write_cases_json(study);
    if (stop.requested()) break;
    // The report: figures, tables and the paper-vs-flightsim verdicts (studies/report/).
    ProcessGroup report(std::chrono::seconds(3));
    report.start({"report " + study.id,
                  {"/usr/bin/python3", FLIGHTSIM_SOURCE_DIR "/studies/report/build_report.py", "--study", study.id,
                   "--runs", study.folder.string(), "--out", (study.folder / "report").string(), "--commit",
                   source_commit(), "--date", today()},
                  study.folder / "logs" / "report.out",
                  {}});
    std::optional<ProcessExit> built;
    while (!(built = report.wait_any(std::chrono::milliseconds(500), stop.fd())) && !stop.requested()) {}
    if (!built || built->exit_code != 0) {
      say("the report of study " + study.id + " failed: " + (built ? describe(*built) : std::string("interrupted")));
      ++failed;
    } else {
      say("study " + study.id + ": report in " + (study.folder / "report" / "index.html").string());
    }
  }
  if (stop.requested()) {
    say("interrupted; `flightsim study " + options.study + " --resume` (same --out) flies the cases left");
    return 130;
  }
  return failed == 0 ? 0 : 1;
}

}  // namespace flightsim::launcher
