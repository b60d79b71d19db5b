// grainproof: one executable, subcommands registered by their own files (commands.hpp).
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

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
  // An unknown first word is a mistyped subcommand: name it and the known ones (CLI11 would only say that a
  // subcommand is required).
  if (argc > 1 && argv[1][0] != '-') {
    const CLI::App& registered = app;
    std::string known;
    bool found = false;
    for (const CLI::App* sub : registered.get_subcommands([](const CLI::App*) { return true; })) {
      known += (known.empty() ? "" : ", ") + sub->get_name();
      found = found || sub->check_name(argv[1]);
    }
    if (!found) {
      std::cerr << "grainproof: unknown subcommand '" << argv[1] << "' (known: " << known << "; see grainproof --help)\n";
      return grainproof::cli::exit_usage;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "grainproof: " << e.what() << " (see grainproof --help)\n";
    return grainproof::cli::exit_usage;
  }
  return grainproof::cli::last_exit_code();
}
