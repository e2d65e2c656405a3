#pragma once
/// @file poly_ref.h
/// PolyRef: a 64-bit opaque, generational handle to one polygon of a NavMesh.
///
/// Layout (low to high bits): polygon index (16 bits), tile slot (22 bits), slot salt (26 bits).
/// A slot's salt changes every time the slot's tile is replaced or removed, so a ref issued for
/// an older tile no longer matches and queries report QueryStatus::StaleRef instead of following
/// it. Value 0 is the null ref (salts start at 1). Ideas from Detour's dtPolyRef and Box2D's ids.
///
/// Threading: a plain value, copy freely between threads.

#include <compare>
#include <cstdint>

namespace nav::runtime {

/// Handle to one polygon; 0 = null. Compare, hash and store it; decode it only through NavMesh.
struct PolyRef {
  uint64_t value = 0;  ///< the encoded handle; 0 = null

  /// True for a non-null ref (it may still be stale).
  constexpr explicit operator bool() const noexcept { return value != 0; }
  friend constexpr auto operator<=>(const PolyRef&, const PolyRef&) = default;
};

/// Bits of the polygon index in a ref.
inline constexpr int kPolyRefPolyBits = 16;
/// Bits of the tile slot in a ref: at most 2^22 tiles are resident at once.
inline constexpr int kPolyRefSlotBits = 22;
/// Bits of the slot salt in a ref (wraps back to 1 after 2^26 - 1 reuses of one slot).
inline constexpr int kPolyRefSaltBits = 26;
/// Most tile slots a NavMesh can hold.
inline constexpr uint32_t kMaxTileSlots = 1u << kPolyRefSlotBits;

/// Packs (salt, slot, polygon) into a ref. salt must be non-zero for a non-null ref.
constexpr PolyRef encodePolyRef(uint32_t salt, uint32_t slot, uint32_t poly) noexcept {
  return PolyRef{(static_cast<uint64_t>(salt) << (kPolyRefPolyBits + kPolyRefSlotBits)) |
                 (static_cast<uint64_t>(slot) << kPolyRefPolyBits) | poly};
}
/// The polygon index inside its tile.
constexpr uint32_t polyIndexOf(PolyRef ref) noexcept {
  return static_cast<uint32_t>(ref.value & ((1u << kPolyRefPolyBits) - 1));
}
/// The tile slot.
constexpr uint32_t slotOf(PolyRef ref) noexcept {
  return static_cast<uint32_t>((ref.value >> kPolyRefPolyBits) & ((1u << kPolyRefSlotBits) - 1));
}
/// The slot salt (generation).
constexpr uint32_t saltOf(PolyRef ref) noexcept {
  return static_cast<uint32_t>(ref.value >> (kPolyRefPolyBits + kPolyRefSlotBits));
}

}  // namespace nav::runtime
