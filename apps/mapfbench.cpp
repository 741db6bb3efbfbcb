// The `mapfbench` command line: solve | validate | list | generate | sweep | merge, and
// --version. Each subcommand lives in apps/commands/; this file only dispatches and maps errors
// to exit codes (0 success, 1 not solved / invalid, 2 bad input).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "apps/commands/command.hpp"
#include "mapfbench/error.hpp"
#include "mapfbench/harness/run.hpp"

namespace {

// The release (CMake's project version), the source revision and the build type: the same
// revision and build type every result record carries, so a bug report can name the binary.
std::string version_line() {
  const std::string type = mapfbench::build_type();
  return std::string("mapfbench ") + MAPFBENCH_VERSION + " (revision " + mapfbench::git_revision() +
         ", " + (type.empty() ? std::string("no build type") : type + " build") + ")";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mapfbench: a research harness for Multi-Agent Path Finding"};
  app.set_version_flag("--version", version_line(),
                       "Print the version, git revision and build type, and exit");
  app.require_subcommand(1);
  auto& table = mapfbench::cli::commands();
  std::sort(table.begin(), table.end(),
            [](const auto& a, const auto& b) { return a.order < b.order; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> runners;
  for (auto& c : table) {
    CLI::App* sub = app.add_subcommand(c.name, c.doc);
    runners.emplace_back(sub, c.setup(*sub));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, like every other bad input ("error: --threads: expects an int >= 1, got 0").
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  try {
    for (auto& [sub, run] : runners)
      if (sub->parsed()) return run();
  } catch (const mapfbench::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 2;
}
