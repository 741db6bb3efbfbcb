// Subcommands of the `mapfbench` CLI register themselves here, one file each, so adding a
// subcommand never edits main().
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "mapfbench/param_range.hpp"

namespace mapfbench::cli {

// Declares the subcommand's options on `sub` and returns the function that runs it (its return
// value is the process exit code). Errors are thrown as mapfbench::Error (exit code 2).
using CommandSetup = std::function<std::function<int()>(CLI::App& sub)>;

struct CommandEntry {
  std::string name;
  std::string doc;
  int order;  // position in --help
  CommandSetup setup;
};

std::vector<CommandEntry>& commands();
bool register_command(std::string name, std::string doc, int order, CommandSetup setup);

// A CLI11 check (pass it to ->transform) from a declared range, the same one parameters use, so a
// bad value is one line with the range in words ("--threads: expects an int >= 1, got 0") and the
// text CLI11 then converts is the number the check accepted (no octal "010", no wrap-around of
// "-1").
template <class T>
CLI::Validator within(const ParamRange<T>& range) {
  return CLI::Validator(
      [range](std::string& text) {
        const ParsedNumber<T> n = parse_number<T>(text, range);
        if (n.error.empty()) text = fmt::format("{}", n.value);
        return n.error;
      },
      range.bounds());
}

// Parses repeated `--set key=value` options into (key, value) pairs; throws on a missing '='.
std::vector<std::pair<std::string, std::string>> parse_sets(const std::vector<std::string>& sets);

}  // namespace mapfbench::cli
