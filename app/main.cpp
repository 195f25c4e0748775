// SPDX-License-Identifier: MIT
// The chutewear command line: wiring only (parse arguments, call the library, map errors to
// exit codes: 0 ok, 1 run failure, 2 bad input, 130 interrupted).
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <string>

#include "app/calibrate_command.hpp"
#include "app/fem_command.hpp"
#include "app/report_command.hpp"
#include "app/run_command.hpp"
#include "app/runtime_environment.hpp"
#include "app/sweep_command.hpp"
#include "core/error.hpp"
#include "dem/parallel.hpp"

namespace {

// CLI11's PositiveNumber lets NaN through and prints its upper bound, DBL_MAX, in full.
const CLI::Validator kPositiveCount(
    [](const std::string& text) -> std::string {
      std::size_t end = 0;
      long long n = 0;
      try {
        n = std::stoll(text, &end);
      } catch (const std::exception&) {
      }
      return end == text.size() && n >= 1 ? "" : "must be a whole number ≥ 1, got '" + text + "'";
    },
    "INT ≥ 1");
const CLI::Validator kPositiveSeconds(
    [](const std::string& text) -> std::string {
      std::size_t end = 0;
      double v = 0.0;
      try {
        v = std::stod(text, &end);
      } catch (const std::exception&) {
      }
      return end == text.size() && std::isfinite(v) && v > 0.0
                 ? ""
                 : "must be a finite number of seconds > 0, got '" + text + "'";
    },
    "SECONDS > 0");

}  // namespace

int main(int argc, char** argv) {
  using namespace chutewear::app;
  ensure_runtime_environment(argv);
  CLI::App cli{"chutewear: DEM–FEM simulation of conveyor transfer-chute wear"};
  cli.require_subcommand(1);

  CalibrateArgs calibrate;
  CLI::App* calibrate_cmd = add_calibrate_command(cli, calibrate);

  RunArgs run;
  CLI::App* run_cmd = cli.add_subcommand("run", "Run a case file and write its results");
  run.case_path = CHUTEWEAR_DEFAULT_CASE;
  run_cmd->add_option("case", run.case_path,
                      "case file (YAML); default: the bundled transfer chute (coal, 3 m/s, 30°)");
  run_cmd->add_option("--out", run.out_dir, "output folder (default: results/<case name>)");
  run.threads = chutewear::available_cores();
  run_cmd
      ->add_option("--threads", run.threads,
                   "OpenMP threads (default: the cores this process may use: affinity, cgroup)")
      ->check(kPositiveCount)
      ->capture_default_str();
  run_cmd->add_flag("--quiet,-q", run.quiet, "no progress display");
  run_cmd->add_flag("--resume", run.resume,
                    "continue a stopped run from the checkpoint in its output folder");
  run_cmd
      ->add_option("--checkpoint-every", run.checkpoint_seconds,
                   "wall-clock seconds between checkpoints")
      ->check(kPositiveSeconds)
      ->capture_default_str();
  run_cmd->add_flag("--no-report", run.no_report,
                    "do not write the report of a chute case (chutewear report)");

  std::string check_path;
  CLI::App* check_cmd = cli.add_subcommand("check", "Validate a case file without running it");
  check_cmd->add_option("case", check_path, "case file (YAML)")->required();
  bool check_expanded = false;
  check_cmd->add_flag("--expanded", check_expanded,
                      "print the case as it runs (a scenario's expansion, as case_expanded.yaml) "
                      "instead of the summary line");

  std::string fem_path, fem_out;
  bool fem_quiet = false;
  CLI::App* fem_cmd = cli.add_subcommand("fem", "Solve a standalone plate FEM case (docs/fem.md)");
  fem_cmd->add_option("case", fem_path, "FEM case file (YAML)")->required();
  fem_cmd->add_option("--out", fem_out, "output folder (default: results/<case name>)");
  fem_cmd->add_flag("--quiet,-q", fem_quiet, "no report on stdout");

  SweepArgs sweep;
  CLI::App* sweep_cmd = cli.add_subcommand(
      "sweep", "Run a design study: a base case over lists of values (docs/studies.md)");
  sweep_cmd->add_option("study", sweep.study_path, "study file (YAML)")->required();
  sweep_cmd->add_option("--out", sweep.out_dir, "study folder (default: results/<study name>)");
  sweep_cmd->add_option("--threads-per-case", sweep.threads_per_case, "OpenMP threads per case")
      ->check(kPositiveCount);
  sweep_cmd
      ->add_option("--parallel", sweep.parallel_cases,
                   "cases at a time on this machine (default: cores / threads per case)")
      ->check(kPositiveCount);
  sweep_cmd->add_flag("--quiet,-q", sweep.quiet, "no progress lines");

  std::string report_dir, report_out;
  bool report_quiet = false;
  CLI::App* report_cmd = cli.add_subcommand(
      "report", "Write the HTML report (figures, key numbers, warnings) of a results folder");
  report_cmd->add_option("results", report_dir, "results folder of a run")->required();
  report_cmd->add_option("--out", report_out, "report folder (default: RESULTS/report)");
  report_cmd->add_flag("--quiet,-q", report_quiet, "no messages on stdout");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*run_cmd) return run_command(run);
    if (*calibrate_cmd) return run_calibrate_command(*calibrate_cmd, calibrate);
    if (*check_cmd) return check_command(check_path, check_expanded);
    if (*fem_cmd) return run_fem_command(fem_path, fem_out, fem_quiet);
    if (*report_cmd) return run_report_command(report_dir, report_out, report_quiet);
    if (*sweep_cmd) return run_sweep_command(sweep);
  } catch (const chutewear::InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
