#pragma once
// Sub-commands of `dvlc`; each lives in <name>_command.cpp.
#include <CLI/CLI.hpp>

namespace dvlc::tools {

void add_run_command(CLI::App& app, int& exit_code);
void add_demo_command(CLI::App& app, int& exit_code);
void add_vlm_serve_command(CLI::App& app, int& exit_code);
void add_bench_command(CLI::App& app, int& exit_code);
void add_launch_command(CLI::App& app, int& exit_code);
void add_mission_command(CLI::App& app, int& exit_code);
void add_status_command(CLI::App& app, int& exit_code);
void add_faults_command(CLI::App& app, int& exit_code);

}  // namespace dvlc::tools
