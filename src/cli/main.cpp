// staralgo: command-line front end. Only calls the public API.
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "commands.h"
#include "staralgo/core/error.h"
#include "staralgo/core/version.h"

namespace {
// A message quotes what the user gave, which may be binary: control bytes and bytes that are not
// UTF-8 are printed as \xNN, not sent raw to the terminal.
std::string printable(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    for (int k = 1; k < len; ++k)
      if (i + k >= s.size() || (static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) len = 0;
    if (len == 1 && (c >= 0x20 || c == '\n' || c == '\t') && c != 0x7F) {
      out += s[i];
    } else if (len > 1) {
      out.append(s, i, static_cast<std::size_t>(len));
    } else {
      out += fmt::format("\\x{:02x}", c);
      len = 1;
    }
    i += static_cast<std::size_t>(len);
  }
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"staralgo: squad movement planning for StarCraft: Brood War (MCTSCD and Negamax)"};
  app.set_version_flag("--version", std::string("staralgo ") + staralgo::version());
  app.option_defaults()->always_capture_default();  // --help shows every option's default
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
  // An unknown first word is a mistyped command: say so (CLI11 would say "A subcommand is
  // required").
  if (argc > 1 && argv[1][0] != '-') {
    const std::string first = argv[1];
    std::string known;
    bool found = false;
    for (const auto& c : commands) {
      found |= c.sub->check_name(first);
      known += (known.empty() ? "" : ", ") + c.sub->get_name();
    }
    if (!found) {
      std::fprintf(stderr, "staralgo: unknown command '%s' (commands: %s; --help for more)\n", printable(first).c_str(), known.c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error exits 2, as a bad input does (CLI11's own
    // codes, 105-109, are not part of our interface).
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    for (const auto& c : commands)
      if (c.sub->parsed()) return c.run();
  } catch (const staralgo::Error& e) {
    std::fprintf(stderr, "staralgo: error: %s\n", printable(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "staralgo: internal error: %s\n", printable(e.what()).c_str());
    return 3;
  }
  return 1;
}
