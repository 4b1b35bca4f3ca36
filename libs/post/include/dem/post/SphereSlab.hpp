#pragma once
/// \file SphereSlab.hpp
/// The exact volume of a sphere inside a horizontal slab: what a layer's packing fraction is
/// made of (issue 5: "packing fraction from the exact volume of each sphere inside the slab").

namespace dem::post {

/// The volume of a spherical cap of height h, 0 <= h <= 2R:  V = pi h^2 (3R - h) / 3  [m^3].
/// h is clamped to [0, 2R] (0 below, the whole sphere above).
double capVolume(double radius, double height);

/// The volume of the part of a sphere (centre height `centreZ`, radius R) that lies between
/// the planes z = lower and z = upper (lower <= upper)  [m^3]:
///     V = pi [R^2 u - u^3/3] from u1 to u2,  u = z - centreZ clipped to [-R, R],
/// the integral of the disc area pi (R^2 - u^2) over the slab. 0 when they do not overlap.
double sphereVolumeInSlab(double centreZ, double radius, double lower, double upper);

/// sphereVolumeInSlab / (4/3 pi R^3): the fraction of the sphere inside the slab, in [0, 1].
double sphereFractionInSlab(double centreZ, double radius, double lower, double upper);

}  // namespace dem::post
