// atc-loop's run: the scenarios flown by atc-sim with atc-advisor advising and atc-controller
// clearing over a private loopback domain, paced by the service, each against its baseline
// flown without advice in this process; the losses of separation classed.
#pragma once

#include <atomic>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace atc::service::loop {

/// The run's options (atc-loop's command line, checked).
struct LoopOptions {
  std::string scenarios_file;             ///< --scenarios FILE, or
  std::optional<std::size_t> generate;    ///< --generate N (with seed)
  std::uint64_t seed = 0;                 ///< --seed S: the scenarios', noise's and perturbation's
  bool plausible = false;                 ///< --plausible: generated as simulator::plausible()
  std::string config_file;                ///< --config FILE for atc-advisor ("" its own search)
  std::optional<std::string> model_file;  ///< --model FILE
  bool no_model = false;                  ///< --no-model: search only
  double delay_s = 5.0;                   ///< atc-controller's --delay
  double reaction_delay_s = 5.0;          ///< atc-sim's --reaction-delay (the pilot)
  /// atc-advisor's --act-delay, the time to act it verifies for; default delay + reaction. A
  /// larger one flies a controller and a pilot quicker than the service assumes.
  std::optional<double> act_delay_s;
  bool noise = false, perturb = false;  ///< atc-sim's --noise and --perturb
  int domain = 0;
  std::string profile = "local";
  double min_warning_s = 120.0;    ///< a baseline loss beginning this early is "present"
  double max_duration_s = 1500.0;  ///< data seconds a scenario flies at most
  std::string out_dir;             ///< --out DIR ("" none: a temporary directory)
  std::string bin_dir;             ///< where atc-sim, atc-advisor and atc-controller are
};

/// Flies every scenario and returns the report (docs/ICD.md, atc-loop --json). Progress, one
/// line a scenario, on stderr. Throws common::InputError (an unreadable scenario file, no
/// scenarios, an --out that cannot be made), or std::runtime_error when a program
/// fails or stops answering, or once `stop` is set (a signal): the programs it started are
/// stopped on the way out.
nlohmann::ordered_json run_loop(const LoopOptions& options, const std::atomic<bool>& stop);

}  // namespace atc::service::loop
