// The bench will need Bullet in double precision; the build must link that one.
#include <catch2/catch.hpp>

#include "machine/bullet_precision.hpp"

TEST_CASE("Bullet is linked in double precision", "[machine]") {
  CHECK(machine::bullet_scalar_bytes() == 8);
  CHECK(machine::bullet_version() >= 300);
}
