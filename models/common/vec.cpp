// Compiled once so that the header is checked on its own.
#include "models/common/vec.hpp"
