#pragma once
// Which Bullet the build links: the bench needs double precision (bullet-float64), because
// its stiff joints and the 400 mm cutter's rim speed lose too much in float.
namespace machine {
int bullet_scalar_bytes();  // sizeof(btScalar) in the linked Bullet
int bullet_version();       // btGetVersion()
}  // namespace machine
