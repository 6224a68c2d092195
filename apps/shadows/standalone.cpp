// `nvis-shadows`: the shadows subcommand alone, so it can be built and timed
// without the rest of the nvis tool (not installed; EXCLUDE_FROM_ALL).
#include <CLI/CLI.hpp>

#include "shadows/command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"nvis-shadows: the `nvis shadows` subcommand on its own", "nvis-shadows"};
  app.require_subcommand(1);
  nvis::cli::add_shadows_command(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
