#pragma once
/// @brief Contact history (tangential spring, rolling spring) keyed by stable ids: (sphere id, sphere id)
/// for sphere pairs, (sphere id, wall id) for walls. A contact that is not touching during a force
/// pass loses its history, as in LIGGGHTS (tangential_model_history.h, surfacesClose).
/// Keys by id, not by index, so histories survive reordering and (later) migration between ranks.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <unordered_map>

namespace clumpflow::dem {

/// Ordered pair of ids; for sphere pairs first < second, for walls (sphere id, wall id).
struct ContactKey {
  std::uint64_t first = 0;
  std::uint64_t second = 0;
  friend bool operator==(const ContactKey&, const ContactKey&) = default;
};

/// Walls are numbered below 2^24 in a wall contact key; a triangle-mesh contact also carries the triangle
/// it was closest to (see Engine's mesh contacts): second = wall | (triangle + 1) << 24.
inline constexpr unsigned kWallIndexBits = 24;
inline constexpr std::uint64_t kMaxWalls = std::uint64_t{1} << kWallIndexBits;
[[nodiscard]] constexpr ContactKey wall_contact_key(std::uint64_t sphere, std::uint64_t wall) { return {sphere, wall}; }
[[nodiscard]] constexpr ContactKey mesh_contact_key(std::uint64_t sphere, std::uint64_t wall, std::uint64_t triangle) {
  return {sphere, wall | ((triangle + 1) << kWallIndexBits)};
}

struct ContactKeyHash {
  std::size_t operator()(const ContactKey& key) const noexcept {
    // splitmix64-style mixing of both halves
    std::uint64_t x = key.first * 0x9E3779B97F4A7C15ULL ^ (key.second + 0x7F4A7C159E3779B9ULL + (key.first << 6));
    x ^= x >> 30;
    x *= 0xBF58476D1CE4E5B9ULL;
    x ^= x >> 27;
    x *= 0x94D049BB133111EBULL;
    x ^= x >> 31;
    return static_cast<std::size_t>(x);
  }
};

struct ContactHistory {
  /// m, accumulated tangential displacement of the first body relative to the second, kept in the
  /// current tangent plane.
  Eigen::Vector3d tangential_displacement = Eigen::Vector3d::Zero();
  /// N m, spring torque of the elastic–plastic rolling model (EPSD2), acting on the second body
  /// (the first gets its negative), kept in the current tangent plane.
  Eigen::Vector3d rolling_torque = Eigen::Vector3d::Zero();
};

/// Histories of one kind of contact across force passes: touch() every touching contact during a
/// pass, then end_pass(); contacts not touched in the pass are forgotten.
class ContactHistoryStore {
 public:
  /// The history of `key` carried from the previous pass (or a fresh one), stored for this pass.
  ContactHistory& touch(const ContactKey& key) {
    auto [it, inserted] = current_.try_emplace(key);
    if (inserted) {
      if (const auto old = previous_.find(key); old != previous_.end()) it->second = old->second;
    }
    return it->second;
  }
  /// As touch(key), but a contact new in this pass starts from `carried` (if not null) instead of a fresh
  /// history: a contact that moved to another key (a sphere sliding onto the next mesh triangle) keeps its springs.
  ContactHistory& touch(const ContactKey& key, const ContactHistory* carried) {
    auto [it, inserted] = current_.try_emplace(key);
    if (inserted) {
      if (const auto old = previous_.find(key); old != previous_.end()) it->second = old->second;
      else if (carried != nullptr) it->second = *carried;
    }
    return it->second;
  }
  /// Ends a pass: this pass's contacts become the carried ones.
  void end_pass() {
    previous_.swap(current_);
    current_.clear();
  }
  /// History of the last completed pass, or nullptr.
  [[nodiscard]] const ContactHistory* find(const ContactKey& key) const {
    const auto it = previous_.find(key);
    return it == previous_.end() ? nullptr : &it->second;
  }
  /// Number of contacts of the last completed pass.
  [[nodiscard]] std::size_t size() const { return previous_.size(); }

 private:
  std::unordered_map<ContactKey, ContactHistory, ContactKeyHash> previous_;
  std::unordered_map<ContactKey, ContactHistory, ContactKeyHash> current_;
};

}  // namespace clumpflow::dem
