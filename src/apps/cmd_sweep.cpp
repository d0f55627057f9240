#include "apps/Commands.h"
namespace vservo::cli { int run_sweep(const Arguments &) { return 1; } }
