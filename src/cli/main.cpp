// staralgo: command-line front end. Only calls the public API.
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <vector>

#include "commands.h"
#include "staralgo/core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"staralgo: squad movement planning for StarCraft: Brood War (MCTSCD and Negamax)"};
  app.require_subcommand(1);
  const std::vector<staralgo::cli::Command> commands = {
      staralgo::cli::register_units(app),
      staralgo::cli::register_combat(app),
      staralgo::cli::register_fidelity(app),
      staralgo::cli::register_map(app),
      staralgo::cli::register_plan(app),
      staralgo::cli::register_match(app),
      staralgo::cli::register_bench(app),
      staralgo::cli::register_algorithms(app),
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (const auto& c : commands)
      if (c.sub->parsed()) return c.run();
  } catch (const staralgo::Error& e) {
    std::fprintf(stderr, "staralgo: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "staralgo: internal error: %s\n", e.what());
    return 3;
  }
  return 1;
}
