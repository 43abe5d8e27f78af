// The `perifrac` command: `run` and `check` a case file; `keys` lists what it may hold.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#include "perifrac/app/commands.hpp"
#include "perifrac/comm/communicator.hpp"

namespace {

int run_main(int argc, char** argv);

}  // namespace

// Under mpirun every rank runs the same command; rank 0 alone speaks (the others' messages
// would repeat it, and every error is collective: the same on every rank).
int main(int argc, char** argv) {
  perifrac::Communicator::start(argc, argv);
  if (!perifrac::Communicator::world().root()) {
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr)) return 1;
  }
  const int code = run_main(argc, argv);
  perifrac::Communicator::finish();
  return code;
}

namespace {

int run_main(int argc, char** argv) {
  CLI::App app{"perifrac: coupled total- and semi-Lagrangian peridynamics"};
  app.set_version_flag("--version", std::string("perifrac ") + PERIFRAC_VERSION);
  app.require_subcommand(1);

  perifrac::RunOptions options;
  // run: the case, or --restart DIR (its case is in the checkpoint).
  auto add_common = [&options](CLI::App* command, bool case_required) {
    CLI::Option* case_option = command->add_option("case", options.case_path, "case file (YAML)");
    if (case_required) case_option->required();
    command->add_option("--set", options.overrides, "override a case value: key.path=value")
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    command->add_option("--unset", options.unsets,
                        "remove a key of the case (its default applies): key.path")
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    command->add_option("--threads", options.threads, "OpenMP threads (default: all cores)")
        ->check(CLI::PositiveNumber);
    // 1024-based units: 2G is 2 GiB, as free(1) and the message's GiB count. CLI11 applies
    // the units first; the check then sees the bytes: "0G" is 0, and a "-5" without a unit
    // is left as given ("-5G" wraps around and AsSizeValue reports an overflow).
    const CLI::Validator positive_size(
        [](std::string& size) {
          const bool bad = size.empty() || size[0] == '-' ||
                           size.find_first_not_of('0') == std::string::npos;
          return bad ? std::string("a size above 0 is needed: bytes, or e.g. 2G, 512M")
                     : std::string();
        },
        "");
    command->add_option("--max-memory", options.max_memory,
                        "refuse a case whose estimated memory exceeds SIZE (e.g. 2G, 512M, "
                        "bytes; exit 2)")
        ->transform(CLI::AsSizeValue(false))
        ->check(positive_size);
  };
  CLI::App* run = app.add_subcommand("run", "run a case");
  add_common(run, false);
  CLI::Option* output = run->add_option("-o,--output", options.output_dir,
                                        "output folder (default: beside the case, named after it)");
  CLI::Option* overwrite = run->add_flag(
      "--overwrite", options.overwrite,
      "replace the files of another run in the output folder (else refused, exit 2)");
  run->add_option("--restart", options.restart_dir,
                  "continue the run in DIR from DIR/checkpoint.h5 (no case file; --set may change "
                  "time.end_time, time.steps, time.max_iterations, time.tolerance and output.*)")
      ->excludes(output)
      ->excludes(overwrite)
      ->excludes(run->get_option("case"));
  CLI::App* check = app.add_subcommand("check", "validate a case and print its size, without running");
  add_common(check, true);
  CLI::App* keys = app.add_subcommand(
      "keys", "list every key of the case file: path, type, default, bounds and doc");
  bool json = false, markdown = false;
  CLI::Option* json_flag = keys->add_flag("--json", json, "as a JSON array");
  keys->add_flag("--markdown", markdown, "as the key tables of docs/case-file.md")
      ->excludes(json_flag);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : 2;
  }
  if (run->parsed()) {
    if (options.case_path.empty() && options.restart_dir.empty()) {
      std::fprintf(stderr, "perifrac run: give a case file, or --restart DIR\n");
      return 2;
    }
    return perifrac::run_command(options);
  }
  if (keys->parsed())
    return perifrac::keys_command(json       ? perifrac::KeysFormat::json
                                  : markdown ? perifrac::KeysFormat::markdown
                                             : perifrac::KeysFormat::text);
  return perifrac::check_command(options);
}

}  // namespace
