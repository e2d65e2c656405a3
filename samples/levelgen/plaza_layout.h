#pragma once
/// @file plaza_layout.h
/// Where every feature of plaza.glb is, in metres (+Y up, X east, Z south): the open level of
/// the crowd scenarios (convergence, opposing, crossing, random). navbake_levelgen builds the
/// level from these numbers and tests/bake/levelgen_plaza_test.cpp checks the committed file
/// against them. The map is in docs/samples.md.
///
/// Only constexpr data (Point3 and RectXZ come from courtyard_layout.h, itself constexpr only).
///
/// Threading: constants only; safe everywhere.

#include "courtyard_layout.h"

namespace nav::samples::plaza {

// ---- Ground ---------------------------------------------------------------------------------
inline constexpr double kGroundHalfSizeM = 50.0;  ///< the ground spans -50 .. 50 m in x and z
/// Ground slab footprint, centred on the origin (top at y = 0): 100 m x 100 m.
inline constexpr RectXZ kGround{-kGroundHalfSizeM, -kGroundHalfSizeM, kGroundHalfSizeM, kGroundHalfSizeM};
inline constexpr double kGroundThicknessM = 0.3;  ///< the ground slab spans y = -0.3 .. 0
inline constexpr Point3 kCentre{0.0, 0.0, 0.0};   ///< the middle of the plaza, open ground

// ---- Perimeter wall: round the OUTSIDE of the ground square, so the whole 100 m x 100 m of
// ground is inside it; the level's footprint is 101 m x 101 m.
inline constexpr double kWallHeightM = 1.5;     ///< wall top; taller than any agent climb
inline constexpr double kWallThicknessM = 0.5;  ///< walls span 50 .. 50.5 m out from the centre
/// The walls reach down to the ground slab's underside, leaving no gap beside it.
inline constexpr double kWallBottomY = -kGroundThicknessM;

// ---- Pillars: eight 2 m x 2 m axis-aligned square pillars centred on a 30 m circle round the
// origin, pillar k at angle k * 45 degrees from +X towards +Z. Each has vertical sides up to
// kPillarEaveY and a 60 degree gabled top (ridge along z), so it has no flat top to bake.
inline constexpr int kPillarCount = 8;                 ///< pillars on the circle
inline constexpr double kPillarSizeM = 2.0;            ///< pillar edge along x and along z
inline constexpr double kPillarCircleRadiusM = 30.0;   ///< distance of each pillar centre from the origin
inline constexpr double kPillarAngleStepDeg = 45.0;    ///< pillar k is at k * 45 degrees, 0 on +X
inline constexpr double kPillarEaveY = 3.0;            ///< top of the pillars' vertical sides
inline constexpr double kPillarRidgeY = 4.732051;      ///< 3 + tan(60 deg) * 1 m: the gable ridge
inline constexpr double kPillarDiagonalM = 21.213203;  ///< 30 / sqrt(2): x and z of the 45 degree pillars
/// Pillar centres (y = 0: the ground their footprints stand in), pillar k at k * 45 degrees.
inline constexpr Point3 kPillarCentres[kPillarCount] = {
    {kPillarCircleRadiusM, 0.0, 0.0},  {kPillarDiagonalM, 0.0, kPillarDiagonalM},
    {0.0, 0.0, kPillarCircleRadiusM},  {-kPillarDiagonalM, 0.0, kPillarDiagonalM},
    {-kPillarCircleRadiusM, 0.0, 0.0}, {-kPillarDiagonalM, 0.0, -kPillarDiagonalM},
    {0.0, 0.0, -kPillarCircleRadiusM}, {kPillarDiagonalM, 0.0, -kPillarDiagonalM},
};

// ---- Test points ----------------------------------------------------------------------------
inline constexpr Point3 kNorthWestCorner{-40.0, 0.0, -40.0};  ///< open ground, 10 m from two walls
inline constexpr Point3 kSouthEastCorner{40.0, 0.0, 40.0};    ///< open ground, 10 m from two walls

}  // namespace nav::samples::plaza
