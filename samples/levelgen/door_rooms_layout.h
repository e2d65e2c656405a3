#pragma once
/// @file door_rooms_layout.h
/// Where every part of door_rooms.glb is, in metres (+Y up, X east, Z south): two 8 m x 8 m
/// rooms joined by one 1.6 m doorway through a solid wall block, the doorway filled by the door
/// volume node `door_main` (docs/baking.md, "Doors"). navbake_levelgen builds the level from
/// these numbers; tests/bake/doors_level_test.cpp bakes it. The map is in docs/samples.md.
///
/// Only constexpr data (RectXZ and Point3 come from courtyard_layout.h, itself constexpr only).
///
/// Threading: constants only; safe everywhere.

#include "courtyard_layout.h"

namespace nav::samples::door_rooms {

// ---- Floor: one slab under both rooms, the wall block's footprint cut out, the doorway included.
inline constexpr double kFloorY = 0.0;           ///< top of the floor slab
inline constexpr double kFloorThicknessM = 0.2;  ///< the slab spans y = -0.2 .. 0
/// Floor slab footprint: both rooms and the middle wall block, x -9 .. 9, z -4 .. 4.
inline constexpr RectXZ kFloor{-9.0, -4.0, 9.0, 4.0};

// ---- Rooms: 8 m x 8 m each, on either side of the wall block.
inline constexpr RectXZ kWestRoom{-9.0, -4.0, -1.0, 4.0};  ///< x -9 .. -1
inline constexpr RectXZ kEastRoom{1.0, -4.0, 9.0, 4.0};    ///< x 1 .. 9
inline constexpr Point3 kWestRoomCentre{-5.0, 0.0, 0.0};   ///< open floor in the middle of the west room
inline constexpr Point3 kEastRoomCentre{5.0, 0.0, 0.0};    ///< open floor in the middle of the east room

// ---- Walls: 3 m high, 0.2 m thick round the outside of the floor, reaching down to the slab's underside.
inline constexpr double kWallHeightM = 3.0;     ///< wall top
inline constexpr double kWallThicknessM = 0.2;  ///< outer walls span 0.2 m beyond the floor
inline constexpr double kWallBottomY = -kFloorThicknessM;

// ---- The wall block between the rooms, x -1 .. 1, full depth but for the doorway.
inline constexpr double kDoorwayWidthM = 1.6;  ///< the only way between the rooms
/// Doorway: x -1 .. 1, z -0.8 .. 0.8, floor continuous at y = 0.
inline constexpr RectXZ kDoorway{-1.0, -kDoorwayWidthM / 2, 1.0, kDoorwayWidthM / 2};
inline constexpr RectXZ kWallBlockNorth{-1.0, -4.0, 1.0, -kDoorwayWidthM / 2};  ///< z -4 .. -0.8
inline constexpr RectXZ kWallBlockSouth{-1.0, kDoorwayWidthM / 2, 1.0, 4.0};    ///< z 0.8 .. 4

// ---- The door volume: a box node named kDoorNodeName filling the doorway (not solid geometry).
inline constexpr const char* kDoorNodeName = "door_main";  ///< node name, so the door is "door_main"
inline constexpr double kDoorBottomY = 0.0;                ///< the volume spans y = 0 .. 2.5
inline constexpr double kDoorTopY = 2.5;
/// The volume's footprint: the doorway.
inline constexpr RectXZ kDoorVolume = kDoorway;

}  // namespace nav::samples::door_rooms
