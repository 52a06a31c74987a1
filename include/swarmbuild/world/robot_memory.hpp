#pragma once
/// \file
/// The per-robot state an algorithm keeps for itself (its robots' memory: Algorithm 1's
/// passed-left-corner flag, a plug-in's counters), stored by the world beside the robots. The
/// engine knows only its size and alignment (algorithms::MemoryLayout); the algorithm reads it
/// as its own trivially copyable struct (RobotTurn::memory<T>(), World::memory_of<T>()).
/// docs/decisions/0009-rules-as-plug-ins.md.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace swarmbuild::world {

/// One block of zeroed memory per robot, each `stride()` bytes apart and aligned to the
/// layout's alignment. Copying a store copies every robot's memory.
class RobotMemory {
 public:
  RobotMemory() = default;
  RobotMemory(const RobotMemory& other) { *this = other; }
  RobotMemory& operator=(const RobotMemory& other) {
    if (this == &other) return *this;
    allocate(other.robots_, other.size_, other.align_);
    if (other.bytes() != 0) std::memcpy(data_.get(), other.data_.get(), other.bytes());
    return *this;
  }
  RobotMemory(RobotMemory&&) noexcept = default;
  RobotMemory& operator=(RobotMemory&&) noexcept = default;
  ~RobotMemory() = default;

  /// Makes room for `robots` robots' memory of `size` bytes aligned to `align` (a power of
  /// two). Unchanged when the layout and count are; otherwise every robot's memory is zeroed.
  void fit(std::size_t robots, std::size_t size, std::size_t align) {
    if (robots == robots_ && size == size_ && align == align_) return;
    if (align == 0 || (align & (align - 1)) != 0)
      throw std::invalid_argument("robot memory: alignment " + std::to_string(align) + " is not a power of two");
    allocate(robots, size, align);
  }
  /// Bytes per robot as declared (0: the algorithm keeps no memory).
  [[nodiscard]] std::size_t size() const { return size_; }
  /// Bytes from one robot's memory to the next.
  [[nodiscard]] std::size_t stride() const { return stride_; }
  /// Robots it has room for.
  [[nodiscard]] std::size_t robots() const { return robots_; }
  /// Robot `r`'s memory (precondition: r < robots()).
  [[nodiscard]] std::byte* of(std::uint32_t r) { return data_.get() + std::size_t{r} * stride_; }
  [[nodiscard]] const std::byte* of(std::uint32_t r) const { return data_.get() + std::size_t{r} * stride_; }
  /// Zeroes robot `r`'s memory: it starts afresh (algorithms::MemoryLayout says when).
  void clear(std::uint32_t r) {
    if (size_ != 0) std::memset(of(r), 0, size_);
  }
  /// Asks the processor for robot `r`'s memory (a hint: it changes nothing).
  void prefetch(std::uint32_t r) const {
    if (size_ != 0) __builtin_prefetch(of(r));
  }
  /// Robot `r`'s memory as the algorithm's struct `T`; throws std::logic_error when `T` is
  /// larger than, or aligned beyond, the layout the algorithm declared.
  template <class T>
  [[nodiscard]] T& as(std::uint32_t r) {
    static_assert(std::is_trivially_copyable_v<T>, "a robot's memory is a trivially copyable struct");
    if (sizeof(T) > size_ || alignof(T) > align_) [[unlikely]]
      wrong_type(sizeof(T), alignof(T));
    return *std::launder(reinterpret_cast<T*>(of(r)));
  }

 private:
  struct Free {
    std::size_t align;
    void operator()(std::byte* p) const { ::operator delete[](p, std::align_val_t{align}); }
  };
  [[nodiscard]] std::size_t bytes() const { return robots_ * stride_; }
  void allocate(std::size_t robots, std::size_t size, std::size_t align) {
    robots_ = robots;
    size_ = size;
    align_ = align;
    stride_ = size == 0 ? 0 : (size + align - 1) / align * align;
    data_.reset();
    if (bytes() == 0) return;
    data_ = std::unique_ptr<std::byte[], Free>(
        static_cast<std::byte*>(::operator new[](bytes(), std::align_val_t{align})), Free{align});
    std::memset(data_.get(), 0, bytes());
  }
  [[noreturn]] void wrong_type(std::size_t size, std::size_t align) const {
    throw std::logic_error("robot memory: a struct of " + std::to_string(size) + " bytes aligned to " +
                           std::to_string(align) + " read from memory declared as " + std::to_string(size_) +
                           " bytes aligned to " + std::to_string(align_) +
                           " (the algorithm's robot_memory() must name the struct it reads)");
  }

  std::unique_ptr<std::byte[], Free> data_{nullptr, Free{1}};
  std::size_t robots_ = 0;
  std::size_t size_ = 0;
  std::size_t align_ = 1;
  std::size_t stride_ = 0;
};

}  // namespace swarmbuild::world
