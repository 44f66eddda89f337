#pragma once
/// @brief Contact history (tangential spring, rolling spring) keyed by stable ids: (sphere id, sphere id)
/// for sphere pairs, (sphere id, wall id) for walls. A contact that is not touching during a force
/// pass loses its history, as in LIGGGHTS (tangential_model_history.h, surfacesClose).
/// Keys by id, not by index, so histories survive reordering and (later) migration between ranks.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <unordered_map>
#include <utility>
#include <vector>

namespace clumpflow::dem {

/// Ordered pair of ids; for sphere pairs first < second, for walls (sphere id, wall id).
struct ContactKey {
  std::uint64_t first = 0;
  std::uint64_t second = 0;
  friend bool operator==(const ContactKey&, const ContactKey&) = default;
};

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

  using Entry = std::pair<ContactKey, ContactHistory>;
  /// The contacts of the last completed pass, sorted by key (checkpoints; the order is reproducible).
  [[nodiscard]] std::vector<Entry> sorted_entries() const {
    std::vector<Entry> entries(previous_.begin(), previous_.end());
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
      return a.first.first != b.first.first ? a.first.first < b.first.first : a.first.second < b.first.second;
    });
    return entries;
  }
  /// Replaces the carried contacts by `entries` (restart from a checkpoint, between passes).
  void restore(const std::vector<Entry>& entries) {
    previous_.clear();
    current_.clear();
    for (const auto& [key, history] : entries) previous_[key] = history;
  }

 private:
  std::unordered_map<ContactKey, ContactHistory, ContactKeyHash> previous_;
  std::unordered_map<ContactKey, ContactHistory, ContactKeyHash> current_;
};

}  // namespace clumpflow::dem
