// The nvis program: one subcommand per job. A subcommand registers itself
// with one add_*_command line below.
#include <CLI/CLI.hpp>

#include "query/command.hpp"
#include "shadows/command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"nvis: exact global visibility in 2 to 5 dimensions (Grassmann line space)", "nvis"};
  app.set_version_flag("--version", std::string("nvis ") + NVIS_VERSION);
  app.require_subcommand(1);
  nvis::cli::add_query_command(app);
  nvis::cli::add_shadows_command(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
