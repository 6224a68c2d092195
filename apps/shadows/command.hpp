#pragma once
// `nvis shadows SCENE.json ...`: soft shadows from area lights, exact and
// by stratified sampling (docs/shadows.md).
#include <CLI/CLI.hpp>

namespace nvis::cli {

void add_shadows_command(CLI::App& app);

}  // namespace nvis::cli
