#pragma once
// Sub-commands of dvlc-world; each lives in <name>_command.cpp.
#include <CLI/CLI.hpp>

namespace dvlc::tools {

// Each adds its sub-command to the app; the callback stores the exit code.
void add_check_command(CLI::App& app, int& exit_code);
void add_generate_command(CLI::App& app, int& exit_code);
void add_render_command(CLI::App& app, int& exit_code);

}  // namespace dvlc::tools
