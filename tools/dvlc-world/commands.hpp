#pragma once
// Sub-commands of dvlc-world; each lives in <name>_command.cpp.
#include <CLI/CLI.hpp>

namespace dvlc::tools {

struct WorldServerOptions;

// Each adds its sub-command to the app; the callback stores the exit code.
void add_check_command(CLI::App& app, int& exit_code);
void add_generate_command(CLI::App& app, int& exit_code);
void add_render_command(CLI::App& app, int& exit_code);
// The world server is the command without a sub-command (run_command.cpp).
void add_world_server_options(CLI::App& app, WorldServerOptions& o);
int run_world_server_command(const WorldServerOptions& o);

}  // namespace dvlc::tools
