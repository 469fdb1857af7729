// nhmd: command-line entry. Turns exceptions into the documented exit codes:
// 0 ok, 1 check failed, 2 bad input, 3 usage, 4 internal error.
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include "cli/command.hpp"
#include "cli/read_input.hpp"
#include "mesh/error.hpp"

int main(int argc, char** argv) {
  using namespace nhmd;
  CLI::App root{"nhmd: hybrid mesh insertion (Ebeida et al.), with the oracles to check it"};
  root.require_subcommand(1);
  root.set_version_flag("--version", "nhmd 0.1.0");
  std::vector<cli::Command> commands;
  commands.push_back(cli::add_info(root));
  commands.push_back(cli::add_convert(root));
  commands.push_back(cli::add_demo(root));
  commands.push_back(cli::add_insert(root));
  commands.push_back(cli::add_generate(root));
#ifdef NHMD_HAVE_REFERENCE
  commands.push_back(cli::add_check(root));
#endif
  commands.push_back(cli::add_inside(root));
  commands.push_back(cli::add_orient(root));
  commands.push_back(cli::add_offset(root));
  commands.push_back(cli::add_section(root));
  // --linear is global: before the command (nhmd --linear check ...) or among the options of
  // every command that reads a mesh (all but demo, which writes its own).
  cli::add_read_options(root);
  for (auto& c : commands)
    if (c.app->get_name() != "demo") cli::add_read_options(*c.app);
  // The first word that is not an option names the command; CLI11 alone would only say that
  // a subcommand is required.
  for (int i = 1; i < argc; ++i) {
    const std::string_view word = argv[i];
    if (word == "--format") {  // the one global option with a value (the others are flags)
      ++i;
      continue;
    }
    if (word.starts_with("-")) continue;
    std::string names;
    bool known = false;
    for (const auto& c : commands) {
      names += (names.empty() ? "" : ", ") + c.app->get_name();
      known = known || c.app->check_name(std::string(word));
    }
    if (!known) {
      fmt::print(stderr, "nhmd: usage error: unknown command '{}' (commands: {}; nhmd --help)\n", word, names);
      return static_cast<int>(ExitCode::usage);
    }
    break;
  }
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = root.exit(e);
    return rc == 0 ? 0 : static_cast<int>(ExitCode::usage);
  }
  try {
    for (auto& c : commands)
      if (c.app->parsed()) return c.run();
    return static_cast<int>(ExitCode::usage);
  } catch (const InputError& e) {
    fmt::print(stderr, "nhmd: error: {}\n", e.what());
    return static_cast<int>(ExitCode::bad_input);
  } catch (const UsageError& e) {
    fmt::print(stderr, "nhmd: usage error: {}\n", e.what());
    return static_cast<int>(ExitCode::usage);
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "nhmd: internal error: out of memory\n");
    return static_cast<int>(ExitCode::internal);
  } catch (const std::exception& e) {
    fmt::print(stderr, "nhmd: internal error: {}\n", e.what());
    return static_cast<int>(ExitCode::internal);
  }
}
