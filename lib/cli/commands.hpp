// Subcommand registration. Each subcommand lives in its own <name>_cmd.cpp and sets the exit code:
// 0 success, 1 a check failed, 2 bad usage or bad input (one line on stderr naming the problem).
#pragma once

#include <CLI/CLI.hpp>

namespace grainproof::cli {

inline constexpr int exit_ok = 0;
inline constexpr int exit_failed = 1;
inline constexpr int exit_usage = 2;

void set_exit_code(int code);
int last_exit_code();

void register_theory(CLI::App& app);
void register_run(CLI::App&);
void register_verify(CLI::App& app);
void register_analyze(CLI::App& app);
void register_report(CLI::App& app);
void register_export(CLI::App& app);  // export_cmd.cpp: export lammps
void register_import(CLI::App& app);  // import_cmd.cpp: import lammps

}  // namespace grainproof::cli
