#pragma once
/// @file courtyard_layout.h
/// Where every feature of the generated sample levels is, in metres (+Y up, X east, Z south),
/// so that bake and runtime tests can say "a path exists from A to B" or "no polygon at P".
///
/// Standalone: no includes, only constexpr data. navbake_levelgen builds the levels from these
/// same numbers, so the header and samples/levels/*.glb cannot drift apart (a test checks each
/// point against the geometry). The map with every feature is in docs/samples.md.
///
/// Every point's y is the height of the surface the point lies on. Points described as "no
/// polygon" lie where a baked navmesh must have nothing at that height. Walkable points sit at
/// least 0.75 m inside what is left after a 0.5 m agent radius erodes walls and ledges, except
/// the tunnel middles (the centre line of a 2 m passage, 1 m wide once eroded).
///
/// Threading: constants only; safe everywhere.

namespace nav::samples {

/// A point in metres.
struct Point3 {
  double x;  ///< east, metres
  double y;  ///< up, metres
  double z;  ///< south, metres
};

/// An axis-aligned rectangle on the XZ plane, metres.
struct RectXZ {
  double minX;  ///< west edge, metres
  double minZ;  ///< north edge, metres
  double maxX;  ///< east edge, metres
  double maxZ;  ///< south edge, metres
};

/// courtyard.glb: a 42 m x 40 m two-storey level with one of each analytic test feature.
namespace courtyard {

// ---- Whole level ----------------------------------------------------------------------------
inline constexpr RectXZ kGround{0.0, 0.0, 42.0, 40.0};  ///< ground slab footprint (top at y = 0)
inline constexpr double kGroundThicknessM = 0.3;       ///< ground and pool slabs reach y = -0.3
inline constexpr double kWallHeightM = 2.5;            ///< every wall (perimeter, rooms, split walls)
inline constexpr double kWallThicknessM = 0.2;         ///< perimeter walls and room walls
inline constexpr double kUpperFloorY = 3.0;            ///< top of the upper storey, bridge, landings
inline constexpr double kSlabThicknessM = 0.3;         ///< upper slabs span y = 2.7 .. 3.0
/// Clearance under the upper storey and the bridge: 2.7 m (> 2.4 m).
inline constexpr double kUnderSlabClearanceM = kUpperFloorY - kSlabThicknessM;
/// An open point in the middle of the ground courtyard.
inline constexpr Point3 kCourtyardCentre{26.0, 0.0, 24.0};

// ---- North rooms: six 7 m x 7 m rooms along z = 0 .. 7, each with one feature in its south
// wall (the wall line at z = 7) as the ONLY way between the room and the courtyard.
inline constexpr double kRoomWidthM = 7.0;       ///< room k spans x = 7k .. 7k + 7
inline constexpr double kRoomSouthWallZ = 7.0;   ///< centre line of the rooms' south walls
inline constexpr double kDoorwayNarrowM = 0.8;   ///< clear width of room 0's doorway
inline constexpr double kDoorwayWideM = 1.6;     ///< clear width of room 1's doorway

inline constexpr Point3 kDoor08Inside{3.5, 0.0, 3.5};    ///< room 0, behind the 0.8 m doorway
inline constexpr Point3 kDoor08Outside{3.5, 0.0, 9.5};   ///< courtyard in front of the 0.8 m doorway
inline constexpr Point3 kDoor16Inside{10.5, 0.0, 3.5};   ///< room 1, behind the 1.6 m doorway
inline constexpr Point3 kDoor16Outside{10.5, 0.0, 9.5};  ///< courtyard in front of the 1.6 m doorway

inline constexpr double kTunnelLowHeightM = 1.5;   ///< clear height of room 2's tunnel (blocks)
inline constexpr double kTunnelHighHeightM = 2.4;  ///< clear height of room 3's tunnel (passes)
inline constexpr double kTunnelClearWidthM = 2.0;  ///< clear width of both tunnels
inline constexpr double kTunnelMinZ = 5.5;         ///< tunnels run along z = 5.5 .. 8.5
inline constexpr double kTunnelMaxZ = 8.5;         ///< south (courtyard) end of both tunnels
/// Each tunnel's roof ends in a 60 degree gable (ridge at y = 4.75), so it has no flat top.
inline constexpr double kTunnelRidgeY = 4.75;
inline constexpr Point3 kTunnel15Inside{17.5, 0.0, 3.0};   ///< room 2, north end of the 1.5 m tunnel
inline constexpr Point3 kTunnel15Middle{17.5, 0.0, 7.0};   ///< under the 1.5 m roof: no polygon
inline constexpr Point3 kTunnel15Outside{17.5, 0.0, 9.75}; ///< courtyard, south end of the 1.5 m tunnel
inline constexpr Point3 kTunnel24Inside{24.5, 0.0, 3.0};   ///< room 3, north end of the 2.4 m tunnel
inline constexpr Point3 kTunnel24Middle{24.5, 0.0, 7.0};   ///< under the 2.4 m roof: walkable
inline constexpr Point3 kTunnel24Outside{24.5, 0.0, 9.75}; ///< courtyard, south end of the 2.4 m tunnel

inline constexpr double kThinWallThicknessM = 0.05;          ///< room 4's south wall: a 5 cm box
inline constexpr Point3 kThinWallInside{31.5, 0.0, 3.5};     ///< room 4, north of the 5 cm wall
inline constexpr Point3 kThinWallOutside{31.5, 0.0, 9.5};    ///< courtyard, south of the 5 cm wall
inline constexpr Point3 kOneSidedWallInside{38.5, 0.0, 3.5};   ///< room 5, behind the one-sided quad
inline constexpr Point3 kOneSidedWallOutside{38.5, 0.0, 9.5};  ///< courtyard, in front of the quad

// ---- Ramps: three 3 m wide ramps rising east from x = 3 to a 3 m x 3 m landing tower at y = 3.
// Each landing is reachable ONLY by its own ramp.
inline constexpr double kRampFootX = 3.0;             ///< west (low) end of every ramp
inline constexpr double kRampWidthM = 3.0;            ///< ramp and landing width along z
inline constexpr double kLandingLengthM = 3.0;        ///< landing length along x
inline constexpr double kRamp15RunM = 11.196152;      ///< 3 / tan(15 deg)
inline constexpr double kRamp25RunM = 6.433521;       ///< 3 / tan(25 deg)
inline constexpr double kRamp35RunM = 4.284444;       ///< 3 / tan(35 deg)
inline constexpr double kRamp15MinZ = 11.0;           ///< 15 degree ramp spans z = 11 .. 14
inline constexpr double kRamp25MinZ = 17.0;           ///< 25 degree ramp spans z = 17 .. 20
inline constexpr double kRamp35MinZ = 23.0;           ///< 35 degree ramp spans z = 23 .. 26
inline constexpr Point3 kRamp15Foot{1.8, 0.0, 12.5};  ///< ground west of the 15 degree ramp
inline constexpr Point3 kRamp15Middle{kRampFootX + kRamp15RunM / 2, 1.5, 12.5};  ///< on the 15 deg slope
inline constexpr Point3 kRamp15Top{kRampFootX + kRamp15RunM + 1.5, 3.0, 12.5};   ///< its landing
inline constexpr Point3 kRamp25Foot{1.8, 0.0, 18.5};  ///< ground west of the 25 degree ramp
inline constexpr Point3 kRamp25Middle{kRampFootX + kRamp25RunM / 2, 1.5, 18.5};  ///< on the 25 deg slope
inline constexpr Point3 kRamp25Top{kRampFootX + kRamp25RunM + 1.5, 3.0, 18.5};   ///< its landing
inline constexpr Point3 kRamp35Foot{1.8, 0.0, 24.5};  ///< ground west of the 35 degree ramp
inline constexpr Point3 kRamp35Middle{kRampFootX + kRamp35RunM / 2, 1.5, 24.5};  ///< on the 35 deg slope
inline constexpr Point3 kRamp35Top{kRampFootX + kRamp35RunM + 1.5, 3.0, 24.5};   ///< its landing: unreachable

// ---- Step platforms: 4 m x 4 m boxes on the ground, reachable only by stepping up their side.
inline constexpr RectXZ kStep04Rect{21.0, 15.0, 25.0, 19.0};  ///< the 0.4 m platform's footprint
inline constexpr double kStep04HeightM = 0.4;                 ///< climbable (max climb 0.5 m)
inline constexpr Point3 kStep04Top{23.0, 0.4, 17.0};          ///< on the 0.4 m platform
inline constexpr Point3 kStep04Beside{23.0, 0.0, 12.5};       ///< ground north of it
inline constexpr RectXZ kStep07Rect{28.0, 15.0, 32.0, 19.0};  ///< the 0.7 m platform's footprint
inline constexpr double kStep07HeightM = 0.7;                 ///< not climbable
inline constexpr Point3 kStep07Top{30.0, 0.7, 17.0};          ///< on the 0.7 m platform: unreachable
inline constexpr Point3 kStep07Beside{30.0, 0.0, 12.5};       ///< ground north of it

// ---- Area tags.
/// Node `nav_exclude`: a 6 m x 6 m platform (top y = 0.2) filling a hole in the ground, so that
/// once it is excluded nothing at all is left there.
inline constexpr RectXZ kExcludedRect{34.0, 13.0, 40.0, 19.0};
inline constexpr double kExcludedTopY = 0.2;               ///< top of the excluded platform
inline constexpr Point3 kExcludedCentre{37.0, 0.2, 16.0};  ///< on the excluded platform: no polygon
inline constexpr Point3 kBesideExcluded{37.0, 0.0, 21.5};  ///< ground south of it
/// Node `water` (extras nav_area = "water"): an 8 m x 8 m pool floor flush with the ground (y = 0).
inline constexpr RectXZ kWaterRect{2.0, 30.0, 10.0, 38.0};
inline constexpr Point3 kWaterCentre{6.0, 0.0, 34.0};  ///< inside the water area
inline constexpr Point3 kBesideWater{12.0, 0.0, 34.0}; ///< ordinary ground east of the pool

// ---- Upper storey (y = 3): slab B, reached ONLY by the stairs, joined by the bridge to slab A,
// which has a 4 m x 4 m hole.
inline constexpr double kStairRiserM = 0.2;               ///< step height
inline constexpr double kStairTreadM = 0.3;               ///< step depth along z
inline constexpr int kStairSteps = 15;                    ///< 15 x 0.2 m = 3 m
inline constexpr RectXZ kStairsRect{15.5, 23.5, 18.5, 28.0};  ///< stairs rise towards +z
inline constexpr Point3 kStairsFoot{17.0, 0.0, 21.5};     ///< ground north of the first step
inline constexpr Point3 kStairsTop{17.0, 3.0, 29.5};      ///< slab B just south of the top step
inline constexpr RectXZ kSlabBRect{14.0, 28.0, 20.0, 40.0};   ///< upper slab west of the bridge
inline constexpr RectXZ kBridgeRect{20.0, 32.5, 28.0, 35.5};  ///< bridge deck, 3 m wide
inline constexpr RectXZ kSlabARect{28.0, 28.0, 42.0, 40.0};   ///< upper slab east of the bridge
inline constexpr RectXZ kHoleRect{33.0, 32.0, 37.0, 36.0};    ///< hole in slab A
inline constexpr Point3 kUpperB{17.0, 3.0, 34.0};         ///< on slab B
inline constexpr Point3 kOnBridge{24.0, 3.0, 34.0};       ///< on the bridge deck
inline constexpr Point3 kUnderBridge{24.0, 0.0, 34.0};    ///< walkway under the bridge (2.7 m clear)
inline constexpr Point3 kWalkwayNorth{24.0, 0.0, 29.5};   ///< walkway north of the bridge
inline constexpr Point3 kWalkwaySouth{24.0, 0.0, 38.5};   ///< walkway south of the bridge
inline constexpr Point3 kUpperA{31.0, 3.0, 31.0};         ///< on slab A
inline constexpr Point3 kHoleCentre{35.0, 3.0, 34.0};     ///< centre of the hole: no polygon at y = 3
inline constexpr Point3 kBelowHole{35.0, 0.0, 34.0};      ///< ground under the hole (walkable)
inline constexpr Point3 kUnderSlabA{31.0, 0.0, 31.0};     ///< ground under slab A (walkable)

}  // namespace courtyard

/// maze.glb: a 21 x 21 grid of 2 m cells on a floor; walls are whole cells, 2.5 m high, carved
/// by a seeded depth-first search, so exactly one route joins any two open cells.
namespace maze {

inline constexpr int kGridCells = 21;           ///< cells per side (odd: rooms at odd indices)
inline constexpr double kCellSizeM = 2.0;       ///< cell edge, metres; the maze spans 0 .. 42 m
inline constexpr double kWallHeightM = 2.5;     ///< wall cells are boxes this tall
inline constexpr double kFloorThicknessM = 0.3; ///< floor slab y = -0.3 .. 0
inline constexpr unsigned long long kSeed = 0x6e61766261;  ///< splitmix64 seed of the carve
inline constexpr Point3 kStart{3.0, 0.0, 3.0};   ///< entrance: centre of cell (1, 1)
inline constexpr Point3 kGoal{39.0, 0.0, 39.0};  ///< exit: centre of cell (19, 19)

}  // namespace maze

/// The generated terrain (not committed): `navbake_levelgen terrain --size-m 1000 -o big.glb`.
namespace terrain {

inline constexpr double kDefaultSizeM = 1000.0;          ///< edge of the square terrain
inline constexpr int kMaxGridCells = 400;                ///< height samples per side at most
inline constexpr double kMinGridStepM = 2.5;             ///< finest heightmap spacing
inline constexpr unsigned long long kSeed = 0x7465727261;  ///< splitmix64 seed

}  // namespace terrain

}  // namespace nav::samples
