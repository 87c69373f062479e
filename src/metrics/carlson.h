#pragma once
// Carlson's symmetric elliptic integrals R_F and R_D (Carlson 1995, "Numerical
// computation of real or complex elliptic integrals", Numer. Algorithms 10), evaluated by
// the duplication theorem to full double precision.

namespace mrms {

// R_F(x, y, z) = 1/2 Int_0^inf dt / sqrt((t+x)(t+y)(t+z)).
// Requires x, y, z >= 0 and at most one of them zero (throws std::domain_error otherwise).
// Relative error below ~1e-15 for any ratio of the arguments.
double carlson_rf(double x, double y, double z);

// R_D(x, y, z) = 3/2 Int_0^inf dt / ((t+z) sqrt((t+x)(t+y)(t+z))).
// Requires x, y >= 0 (at most one zero) and z > 0 (throws std::domain_error otherwise).
// Note dR_F/dz = -R_D(x, y, z) / 6, used by the MRM gradient.
double carlson_rd(double x, double y, double z);

}  // namespace mrms
