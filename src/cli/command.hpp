// How the nhmd commands plug into main.cpp: each cmd_<name>.cpp defines one add_<name>()
// that declares its CLI11 subcommand and returns the function that runs it.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace nhmd::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;  // returns an exit code (README "Exit codes"); may throw
};

Command add_info(CLI::App& root);
Command add_convert(CLI::App& root);
Command add_demo(CLI::App& root);
Command add_insert(CLI::App& root);
Command add_generate(CLI::App& root);
#ifdef NHMD_HAVE_REFERENCE
Command add_check(CLI::App& root);  // cmd_check.cpp: the oracles of reference/
#endif
Command add_inside(CLI::App& root);
Command add_orient(CLI::App& root);  // cmd_orient.cpp: orient 2D cells (closed ones outward)
Command add_offset(CLI::App& root);  // cmd_offset.cpp: S' (paper 3.3), a debugging aid
Command add_section(CLI::App& root);  // cmd_section.cpp: cross-section pictures

}  // namespace nhmd::cli
