#include "apps/Commands.h"
namespace vservo::cli { int run_track(const Arguments &) { return 1; } }
