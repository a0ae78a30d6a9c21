// augur-service: the Augur DDS service (service/node/service_node.h).
#include <pthread.h>
#include <signal.h>

#include <cstdio>
#include <exception>
#include <iostream>

#include "augur/cli.h"
#include "augur/printable.h"
#include "augur/service/monitor_settings.h"
#include "service_config.h"
#include "service_node.h"
#include "supervisor.h"

namespace augur::service::node {
namespace {

constexpr std::string_view kUsage =
    R"(augur-service: watch aircraft telemetry over DDS, publish alarms and ranked hypotheses

usage: augur-service [--config FILE] [settings]
       augur-service --check-config [--config FILE] [settings]

Takes Telemetry from any publisher in its DDS partitions, monitors every aircraft it
hears with the mask library, and publishes Alarm, Hypotheses, MonitorStatus and
ServiceHealth (idl/augur.idl). Every setting comes from, the later winning: its
default, the --config file (protobuf text format, idl/service_config.proto), the
environment variable in [brackets], the flag. The DDS transport is Cyclone's own
configuration, CYCLONEDDS_URI (deploy/cyclonedds-loopback.xml: this machine only).

SIGTERM or SIGINT stops it within 2 s: ingest ends, every aircraft's final status is
published, the library is closed. Under systemd (Type=notify) it reports READY when it
listens and, with WatchdogSec, WATCHDOG=1 while its ingest thread completes turns: an
ingest stuck for 5 s stops them, and systemd restarts the service. ServiceHealth
(from another thread) goes on meanwhile, its ingest_turn_age_s saying how long ago
ingest last completed a turn.

Exit codes: 0 stopped by a signal, 1 DDS failed while running, 2 a bad flag or
setting, 3 cannot start (the library cannot be opened, DDS cannot be set up), 4
stopped by a signal while ingest was stuck (it did not end within 1 s): exited without
the final status.
)";

std::vector<cli::Option> Options() {
  std::vector<cli::Option> options = {
      {"config", "FILE", "the configuration file, protobuf text format"},
      {"check-config", "", "print the effective configuration and exit (0 valid, 2 not)"},
  };
  const auto& settings = ConfigOptions();
  options.insert(options.end(), settings.begin(), settings.end());
  options.push_back({"version", "", "print the version"});
  options.push_back({"help", "", "show this help"});
  return options;
}

// A setting's error quotes the file or variable it came from: shown Printable.
int BadInput(const Status& status) {
  std::cerr << "augur-service: " << Printable(status.message()) << "\n";
  return cli::kExitBadInput;
}

int Main(int argc, char** argv) {
  const auto options = Options();
  auto args = cli::Arguments::Parse(options, argc, argv, 1);
  if (!args.ok()) return BadInput(args.status());
  if (args->Has("help")) {
    std::cout << kUsage << "\noptions:\n"
              << cli::FormatOptions(options) << "\nknobs of tune (KNOB=VALUE):\n"
              << MonitorKnobHelp();
    return cli::kExitOk;
  }
  if (args->Has("version")) {
    std::cout << "augur-service " AUGUR_VERSION "\n";
    return cli::kExitOk;
  }
  if (!args->positional().empty())
    return BadInput(Status::InvalidArgument("unexpected argument '" + args->positional().front() + "'"));
  const auto environment = AugurEnvironment();
  for (const auto& name : UnknownEnvironment(environment))
    std::cerr << "augur-service: warning: " << Printable(name) << " names no setting (see --help); ignored\n";
  auto config = LoadServiceConfig({args->Value("config"), environment, &*args});
  if (!config.ok()) return BadInput(config.status());
  if (args->Has("check-config")) {
    std::cout << FormatServiceConfig(*config);
    auto monitor = MonitorConfigFrom(*config);  // valid: LoadServiceConfig checked it
    if (!monitor.ok()) return BadInput(monitor.status());
    std::cout << "# the monitor's knobs in effect (tune: \"KNOB=VALUE\" changes one):\n"
              << MonitorKnobValues(*monitor, "#   ");
    return cli::kExitOk;
  }

  // Signals are taken by sigwait below, never delivered to a thread: blocked before
  // DDS starts its threads, which inherit the mask.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  auto node = ServiceNode::Create(*config);
  if (!node.ok()) {
    std::cerr << "augur-service: cannot start: " << Printable(node.status().message()) << "\n";
    return kExitCannotStart;
  }
  LogLine("listening on domain " + std::to_string(config->domain()) + ", partitions [" +
          [&] {
            std::string list;
            for (const auto& p : config->partitions()) list += (list.empty() ? "" : ", ") + p;
            return list.empty() ? std::string("default") : list;
          }() +
          "], service id " + std::to_string(config->service_id()) + ", library " + config->library() + ", " +
          config->mode() + " mode");
  const int exit_code = Supervise(**node, *config, stop_signals);
  node->reset();  // deletes the DDS entities, closes the library
  return exit_code;
}

}  // namespace
}  // namespace augur::service::node

int main(int argc, char** argv) {
  try {
    return augur::service::node::Main(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augur-service: internal error: %s\n", e.what());
    return augur::cli::kExitFailure;
  }
}
