// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief A small RAII HDF5 file for particle output and checkpoints: datasets of doubles and 64-bit integers
/// with any shape, scalar attributes (double, integer, string) on the file, groups or datasets, and reading
/// them back. Groups in a path ("particles/position") are created on demand. Serial (default file driver),
/// so it works without MPI_Init on the parallel HDF5 build the project links (cmake/ClumpflowDependencies.cmake).
/// HDF5 itself is not included here: handles are hid_t values held as int64_t.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace clumpflow::hdf5 {

/// Values of a dataset read back, row-major, with its shape.
template <typename T>
struct Array {
  std::vector<T> values;
  std::vector<std::size_t> shape;
};

class File {
 public:
  /// Creates (truncates) `path` for writing. Throws std::runtime_error naming the path.
  [[nodiscard]] static File create(const std::filesystem::path& path);
  /// Opens an existing file read-only. Throws std::runtime_error naming the path.
  [[nodiscard]] static File open_read_only(const std::filesystem::path& path);
  /// Opens an existing file to add datasets and attributes (e.g. to a file another writer, PETSc's HDF5 viewer,
  /// has written and closed). Throws std::runtime_error naming the path.
  [[nodiscard]] static File open_read_write(const std::filesystem::path& path);

  File(File&& other) noexcept;
  File& operator=(File&& other) noexcept;
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  ~File();  ///< closes; errors are ignored here (call close() to see them)

  /// Flushes and closes; throws std::runtime_error if HDF5 reports a failure.
  void close();
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

  /// Writes a dataset; `shape` defaults to {values.size()}; its product must equal values.size().
  void write(std::string_view dataset, std::span<const double> values, std::vector<std::size_t> shape = {});
  void write(std::string_view dataset, std::span<const std::int64_t> values, std::vector<std::size_t> shape = {});
  void write(std::string_view dataset, std::span<const std::uint64_t> values, std::vector<std::size_t> shape = {});
  /// Creates a group (and its parents); "/" always exists.
  void create_group(std::string_view group);

  /// Scalar attributes on an existing object ("/" is the file's root group).
  void set_attribute(std::string_view object, std::string_view name, double value);
  void set_attribute(std::string_view object, std::string_view name, std::int64_t value);
  void set_attribute(std::string_view object, std::string_view name, std::uint64_t value);
  void set_attribute(std::string_view object, std::string_view name, std::string_view value);

  [[nodiscard]] bool exists(std::string_view object) const;  ///< a group or dataset at that path
  [[nodiscard]] std::vector<std::size_t> shape(std::string_view dataset) const;
  [[nodiscard]] Array<double> read_doubles(std::string_view dataset) const;
  [[nodiscard]] Array<std::int64_t> read_int64(std::string_view dataset) const;
  [[nodiscard]] Array<std::uint64_t> read_uint64(std::string_view dataset) const;
  [[nodiscard]] double double_attribute(std::string_view object, std::string_view name) const;
  [[nodiscard]] std::int64_t int64_attribute(std::string_view object, std::string_view name) const;
  [[nodiscard]] std::uint64_t uint64_attribute(std::string_view object, std::string_view name) const;
  [[nodiscard]] std::string string_attribute(std::string_view object, std::string_view name) const;

  /// The element kinds the file handles (internal, public for the implementation's helpers).
  enum class Kind { float64, int64, uint64 };

 private:
  File(std::int64_t handle, std::filesystem::path path) : handle_(handle), path_(std::move(path)) {}
  void write_raw(std::string_view dataset, Kind kind, const void* data, std::size_t count, std::vector<std::size_t> shape);
  void read_raw(std::string_view dataset, Kind kind, void* data, std::size_t count) const;
  void set_attribute_raw(std::string_view object, std::string_view name, Kind kind, const void* value);
  void attribute_raw(std::string_view object, std::string_view name, Kind kind, void* value) const;
  [[noreturn]] void fail(std::string_view what, std::string_view object) const;

  std::int64_t handle_ = -1;
  std::filesystem::path path_;
};

/// Writes `path` all-or-nothing: `write` fills a File at "<path>.tmp.<pid>", which is closed and renamed over
/// `path` only when complete (rename is atomic on POSIX), so an interrupted or failed write leaves the old
/// file intact. The temporary is removed on failure.
void write_atomically(const std::filesystem::path& path, const std::function<void(File&)>& write);

}  // namespace clumpflow::hdf5
