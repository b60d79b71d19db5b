// grainproof: one executable, subcommands registered by their own files (commands.hpp).
#include <CLI/CLI.hpp>

#include <iostream>

#include "lib/cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"grainproof: verification-first micromechanics of granular packings"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("grainproof ") + GRAINPROOF_VERSION);
  grainproof::cli::register_theory(app);
  grainproof::cli::register_run(app);
  grainproof::cli::register_verify(app);
  grainproof::cli::register_analyze(app);
  grainproof::cli::register_report(app);
  grainproof::cli::register_export(app);
  grainproof::cli::register_import(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "grainproof: " << e.what() << " (see grainproof --help)\n";
    return grainproof::cli::exit_usage;
  }
  return grainproof::cli::last_exit_code();
}
