#pragma once
/// \file
/// Plays a Trace back frame by frame: the reconstruction every picture is drawn from.

#include <cstdint>

#include "swarmbuild/render/frame.hpp"
#include "swarmbuild/render/trace.hpp"

namespace swarmbuild::render {

/// Rebuilds the Frame at any step of a trace. Moving forward costs the steps in between;
/// moving back restarts from frame 0.
class TracePlayer {
 public:
  /// Starts at frame 0. `t` must outlive the player.
  explicit TracePlayer(const Trace& t);
  /// Moves to frame `f`, clamped to the trace. Throws TraceError on a corrupt robot stream.
  void seek(std::int64_t f);
  [[nodiscard]] const Frame& frame() const { return frame_; }

 private:
  void reset();
  void advance();
  const Trace& t_;
  Frame frame_;
  std::size_t offset_ = 0;
  std::size_t side_event_ = 0;
};

}  // namespace swarmbuild::render
