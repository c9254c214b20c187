#include "machine/bullet_precision.hpp"

#include <LinearMath/btScalar.h>

namespace machine {
int bullet_scalar_bytes() { return static_cast<int>(sizeof(btScalar)); }
int bullet_version() { return btGetVersion(); }
}  // namespace machine
