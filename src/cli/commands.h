// The CLI's subcommands. Each registers itself on the CLI11 app and runs when selected.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace staralgo::cli {

/// A registered subcommand: `run` is called when the user selected it.
using Runner = std::function<int()>;
struct Command {
  CLI::App* sub;
  Runner run;
};

Command register_units(CLI::App& app);
Command register_combat(CLI::App& app);
Command register_fidelity(CLI::App& app);
Command register_map(CLI::App& app);
Command register_plan(CLI::App& app);
Command register_match(CLI::App& app);
Command register_bench(CLI::App& app);
Command register_algorithms(CLI::App& app);

}  // namespace staralgo::cli
