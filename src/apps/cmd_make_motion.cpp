#include "apps/Commands.h"
namespace vservo::cli { int run_make_motion(const Arguments &) { return 1; } }
