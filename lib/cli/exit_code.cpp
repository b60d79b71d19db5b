#include "lib/cli/commands.hpp"

namespace grainproof::cli {
namespace {
int g_exit_code = exit_ok;
}
void set_exit_code(int code) { g_exit_code = code; }
int last_exit_code() { return g_exit_code; }
}  // namespace grainproof::cli
