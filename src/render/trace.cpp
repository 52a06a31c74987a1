#include "swarmbuild/render/trace.hpp"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

namespace swarmbuild::render {

using lattice::Cell;

namespace {

constexpr std::string_view kMagic = "SWBTRACE";
/// Inflated bodies above this are refused as corrupt (a 10^5-step, 10^3-robot run is ~100 MB).
constexpr std::uint64_t kMaxBody = std::uint64_t{1} << 32;
/// The largest trace file read, the farthest target cell and the most target cells in one (well
/// beyond the largest run's: --square 4096 has 16.8 M cells within 2048 of the marker).
constexpr std::uintmax_t kMaxTraceFileBytes = std::uintmax_t{1} << 30;
constexpr std::int64_t kMaxTraceCoordinate = std::int64_t{1} << 22;
constexpr std::int64_t kMaxTraceTargetCells = std::int64_t{1} << 25;
/// The largest message or give-up count read (exact in the viewer's JavaScript numbers).
constexpr std::int64_t kMaxTraceCount = std::int64_t{1} << 53;

// --- byte writing

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xffU));
}

void put_varint(std::string& out, std::uint64_t v) {
  while (v >= 0x80U) {
    out.push_back(static_cast<char>((v & 0x7fU) | 0x80U));
    v >>= 7;
  }
  out.push_back(static_cast<char>(v));
}

void put_zigzag(std::string& out, std::int64_t v) {
  put_varint(out, (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63));
}

// --- byte reading, every read bounds-checked

class Reader {
 public:
  Reader(std::string_view bytes, const std::string& where) : bytes_(bytes), where_(where) {}
  [[nodiscard]] bool done() const { return pos_ == bytes_.size(); }
  [[nodiscard]] std::size_t pos() const { return pos_; }
  std::uint8_t byte() {
    if (pos_ >= bytes_.size()) fail("ends early");
    return static_cast<std::uint8_t>(bytes_[pos_++]);
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= std::uint32_t{byte()} << (8 * i);
    return v;
  }
  std::uint64_t varint() {
    std::uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      const std::uint8_t b = byte();
      v |= std::uint64_t{b & 0x7fU} << shift;
      if ((b & 0x80U) == 0) return v;
    }
    fail("has a malformed number");
  }
  std::int64_t zigzag() {
    const std::uint64_t u = varint();
    return static_cast<std::int64_t>(u >> 1) ^ -static_cast<std::int64_t>(u & 1U);
  }
  std::int32_t coordinate() {
    const std::int64_t v = zigzag();
    if (v < std::numeric_limits<std::int32_t>::min() || v > std::numeric_limits<std::int32_t>::max())
      fail("has a coordinate out of range");
    return static_cast<std::int32_t>(v);
  }
  std::string_view take(std::size_t n) {
    if (n > bytes_.size() - pos_) fail("ends early");
    const std::string_view s = bytes_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw TraceError(where_ + ": not a valid swarmbuild trace: " + why);
  }

 private:
  std::string_view bytes_;
  std::string where_;
  std::size_t pos_ = 0;
};

// --- zlib

std::string deflate_bytes(std::string_view raw) {
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string out(size, '\0');
  const int rc = compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
                           static_cast<uLong>(raw.size()), Z_DEFAULT_COMPRESSION);
  if (rc != Z_OK) throw TraceError("trace: compression failed");
  out.resize(size);
  return out;
}

std::string inflate_bytes(std::string_view packed, std::uint64_t raw_size, const Reader& r) {
  if (raw_size > kMaxBody) r.fail("body too large");
  // deflate packs at most about 1032 to 1: a larger claim is a damaged or hostile trace
  if (raw_size > 1100 * static_cast<std::uint64_t>(packed.size()) + 1024) r.fail("body claims more than it can hold");
  std::string out(static_cast<std::size_t>(raw_size), '\0');
  uLongf size = static_cast<uLongf>(raw_size);
  const int rc = uncompress(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(packed.data()),
                            static_cast<uLong>(packed.size()));
  if (rc != Z_OK || size != raw_size) r.fail("body does not inflate");
  return out;
}

// --- the target as row runs [y, x0, x1]

nlohmann::json target_runs(const shape::Shape& s) {
  nlohmann::json runs = nlohmann::json::array();
  const std::vector<Cell>& cells = s.cells();  // sorted by (y, x)
  for (std::size_t i = 0; i < cells.size();) {
    std::size_t j = i;
    while (j + 1 < cells.size() && cells[j + 1].y == cells[i].y && cells[j + 1].x == cells[j].x + 1) ++j;
    runs.push_back({cells[i].y, cells[i].x, cells[j].x});
    i = j + 1;
  }
  return runs;
}

/// A target read back from target_runs' form, checked to be one the simulator could have built.
shape::Shape target_from_json(const nlohmann::json& j, const Reader& r) {
  if (!j.at("bounded").get<bool>()) return shape::Shape::unbounded();
  std::vector<Cell> cells;
  for (const auto& run : j.at("runs")) {
    // read whole, so that nothing is cut to 32 bits before it is checked
    const auto y = run.at(0).get<std::int64_t>();
    const auto x0 = run.at(1).get<std::int64_t>();
    const auto x1 = run.at(2).get<std::int64_t>();
    // a target the simulator could have built: within its extent and cell count
    if (std::abs(y) > kMaxTraceCoordinate || std::abs(x0) > kMaxTraceCoordinate || std::abs(x1) > kMaxTraceCoordinate)
      r.fail("a target run lies beyond the largest target");
    if (x1 < x0) r.fail("bad target run");
    if (static_cast<std::int64_t>(cells.size()) + (x1 - x0 + 1) > kMaxTraceTargetCells)
      r.fail("the target has more cells than the largest target");
    for (auto x = static_cast<std::int32_t>(x0); x <= x1; ++x) cells.push_back({x, static_cast<std::int32_t>(y)});
  }
  bool has_marker = false;
  for (const Cell c : cells) has_marker = has_marker || c == Cell{0, 0};
  if (!has_marker) r.fail("target lacks the marker cell");
  return shape::Shape::from_cells(cells, Cell{0, 0});
}

/// The last robot phase a trace may name.
constexpr world::RobotPhase kLastPhase = world::RobotPhase::returning;

/// Walks one frame of robot codes from `pos` (a trace of format `version`), rewriting version 1
/// state bytes into version 2's layout; returns false when the stream is malformed.
bool skip_robot_frame(std::vector<std::uint8_t>& s, std::size_t& pos, std::int32_t robots, std::uint32_t version) {
  // a jump's coordinate: a zigzag varint that must fit 32 bits, as TracePlayer reads it
  const auto coordinate = [&]() {
    std::uint64_t u = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      if (pos >= s.size()) return false;
      const std::uint8_t b = s[pos++];
      u |= std::uint64_t{b & 0x7fU} << shift;
      if ((b & 0x80U) != 0) continue;
      const std::int64_t v = static_cast<std::int64_t>(u >> 1) ^ -static_cast<std::int64_t>(u & 1U);
      return v >= std::numeric_limits<std::int32_t>::min() && v <= std::numeric_limits<std::int32_t>::max();
    }
    return false;
  };
  for (std::int32_t i = 0; i < robots; ++i) {
    if (pos >= s.size()) return false;
    const std::uint8_t code = s[pos++];
    const std::uint8_t move = code & robot_code::kMoveMask;
    if ((code & ~std::uint8_t{15}) != 0 || move > robot_code::kJump) return false;
    if (move == robot_code::kJump && (!coordinate() || !coordinate())) return false;
    if ((code & robot_code::kState) != 0) {
      if (pos >= s.size()) return false;
      std::uint8_t& st = s[pos++];
      if (version == 1) {
        // version 1: phase | carrying << 3 | on_grid << 4; read into version 2's layout
        if ((st & 7U) > static_cast<std::uint8_t>(world::RobotPhase::idle) || st >= 32) return false;
        st = static_cast<std::uint8_t>((st & 7U) | ((st & 8U) != 0 ? robot_state::kCarrying : 0U) |
                                       ((st & 16U) != 0 ? robot_state::kOnGrid : 0U));
      }
      if ((st & robot_state::kPhaseMask) > static_cast<std::uint8_t>(kLastPhase) || st >= 64) return false;
    }
  }
  return true;
}

}  // namespace

std::string encode_trace(const Trace& t) {
  // body sections: robots, blocks, sides, sites
  std::string robots(t.robot_stream.begin(), t.robot_stream.end());
  std::string blocks;
  put_varint(blocks, t.blocks.size());
  std::int64_t prev = 0;
  for (const BlockEvent& b : t.blocks) {
    put_varint(blocks, static_cast<std::uint64_t>(b.frame - prev));
    put_zigzag(blocks, b.cell.x);
    put_zigzag(blocks, b.cell.y);
    put_varint(blocks, static_cast<std::uint64_t>(b.robot + 1));
    prev = b.frame;
  }
  std::string sides;
  put_varint(sides, t.sides.size());
  prev = 0;
  for (const SideEvent& e : t.sides) {
    put_varint(sides, static_cast<std::uint64_t>(e.frame - prev));
    put_varint(sides, e.block);
    sides.push_back(static_cast<char>((lattice::index(e.dir) << 2) | static_cast<int>(e.state)));
    prev = e.frame;
  }
  // removals, in frame order: frame delta, block
  std::vector<std::pair<std::int64_t, std::size_t>> gone;
  for (std::size_t b = 0; b < t.blocks.size(); ++b)
    if (t.blocks[b].removed >= 0) gone.emplace_back(t.blocks[b].removed, b);
  std::sort(gone.begin(), gone.end());
  std::string removals;
  put_varint(removals, gone.size());
  prev = 0;
  for (const auto& [frame, b] : gone) {
    put_varint(removals, static_cast<std::uint64_t>(frame - prev));
    put_varint(removals, b);
    prev = frame;
  }
  std::string sites;
  std::int64_t last = 0;
  for (const std::int32_t s : t.sites) {
    put_zigzag(sites, s - last);
    last = s;
  }
  // version 3: messages in flight and give-ups, a difference a frame each
  const auto differences = [](const std::vector<std::int64_t>& values) {
    std::string out;
    std::int64_t before = 0;
    for (const std::int64_t v : values) {
      put_zigzag(out, v - before);
      before = v;
    }
    return out;
  };
  const std::string messages = differences(t.messages_in_flight);
  const std::string give_ups = differences(t.give_ups);
  // the oldest version that holds what the trace has: a trace read from version 1 or 2 has no
  // counts to write (version 2); one with a single target is version 3's file, as it always was
  const int version = !t.has_counts() ? 2 : t.retargets.empty() ? 3 : kTraceVersion;
  if (version < 3 && !t.retargets.empty()) throw TraceError("trace: later targets need the message counts too");
  // the header says what the body holds
  nlohmann::json h;
  h["format"] = "swarmbuild-trace";
  h["version"] = version;
  h["info"] = t.info;
  h["frames"] = t.frames;
  h["robots"] = t.robot_count;
  h["goal_blocks"] = t.goal_blocks;
  h["has_sides"] = t.has_sides;
  h["target"] = {{"bounded", t.target.bounded()}, {"runs", target_runs(t.target)}};
  if (version >= 4) {
    nlohmann::json later = nlohmann::json::array();
    for (const Retarget& rt : t.retargets)
      later.push_back({{"frame", rt.frame},
                       {"goal_blocks", rt.goal_blocks},
                       {"target", {{"bounded", rt.target.bounded()}, {"runs", target_runs(rt.target)}}}});
    h["retargets"] = later;
  }
  nlohmann::json caches = nlohmann::json::array();
  for (const Cell c : t.caches) caches.push_back({c.x, c.y});
  h["caches"] = caches;
  h["view"] = {t.view.min.x, t.view.min.y, t.view.max.x, t.view.max.y};
  h["body"] = {{"robots", robots.size()},
               {"blocks", blocks.size()},
               {"sides", sides.size()},
               {"sites", sites.size()},
               {"removals", removals.size()}};
  if (version >= 3) {
    h["body"]["messages"] = messages.size();
    h["body"]["give_ups"] = give_ups.size();
  }
  const std::string header = h.dump();
  const std::string body = robots + blocks + sides + sites + removals + messages + give_ups;
  // magic, version, header, inflated size, deflated body
  std::string out(kMagic);
  put_u32(out, static_cast<std::uint32_t>(version));
  put_u32(out, static_cast<std::uint32_t>(header.size()));
  out += header;
  put_u32(out, static_cast<std::uint32_t>(body.size()));
  out += deflate_bytes(body);
  return out;
}

Trace decode_trace(std::string_view bytes, const std::string& where) {
  Reader r(bytes, where);
  if (bytes.substr(0, kMagic.size()) != kMagic) r.fail("it does not start with SWBTRACE");
  (void)r.take(kMagic.size());
  const std::uint32_t version = r.u32();
  if (version < 1 || version > kTraceVersion)
    throw TraceError(where + ": trace format version " + std::to_string(version) +
                     ", this swarmbuild reads versions 1 to " + std::to_string(kTraceVersion));
  const std::string_view header_text = r.take(r.u32());
  const std::uint32_t raw_size = r.u32();
  const std::string_view packed = bytes.substr(r.pos());
  Trace t;
  // header
  std::size_t n_robots = 0, n_blocks = 0, n_sides = 0, n_sites = 0, n_removals = 0, n_messages = 0, n_give_ups = 0;
  try {
    const nlohmann::json h = nlohmann::json::parse(header_text);
    if (h.at("format") != "swarmbuild-trace") r.fail("wrong format name");
    t.info = h.at("info");
    t.frames = h.at("frames").get<std::int64_t>();
    const auto robots = h.at("robots").get<std::int64_t>();
    if (robots < 0 || robots > std::numeric_limits<std::int32_t>::max()) r.fail("robot count out of range");
    t.robot_count = static_cast<std::int32_t>(robots);
    t.goal_blocks = h.at("goal_blocks").get<std::int64_t>();
    t.has_sides = h.at("has_sides").get<bool>();
    if (t.frames < 1 || t.robot_count < 0) r.fail("no frames");
    t.target = target_from_json(h.at("target"), r);
    if (version >= 4) {
      // targets that took over, each after the one before and within the run
      std::int64_t after = 0;
      for (const auto& e : h.at("retargets")) {
        Retarget rt;
        rt.frame = e.at("frame").get<std::int64_t>();
        rt.goal_blocks = e.at("goal_blocks").get<std::int64_t>();
        if (rt.frame <= after || rt.frame >= t.frames) r.fail("a target takes over out of order or after the run");
        if (rt.goal_blocks < 1 || rt.goal_blocks > kMaxTraceTargetCells) r.fail("a later target's goal out of range");
        rt.target = target_from_json(e.at("target"), r);
        if (!rt.target.bounded()) r.fail("a later target is unbounded");
        after = rt.frame;
        t.retargets.push_back(std::move(rt));
      }
    }
    // a cache's cell is read whole and checked, never cut to 32 bits
    for (const auto& c : h.at("caches")) {
      const auto x = c.at(0).get<std::int64_t>();
      const auto y = c.at(1).get<std::int64_t>();
      if (std::abs(x) > kMaxTraceCoordinate || std::abs(y) > kMaxTraceCoordinate)
        r.fail("a cache lies beyond the largest workspace");
      t.caches.push_back({static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)});
    }
    const auto& v = h.at("view");
    std::array<std::int32_t, 4> corner{};
    for (std::size_t i = 0; i < corner.size(); ++i) {
      const auto c = v.at(i).get<std::int64_t>();
      if (std::abs(c) > 2 * kMaxTraceCoordinate) r.fail("the view is larger than any run's");
      corner[i] = static_cast<std::int32_t>(c);
    }
    t.view = lattice::Box{{corner[0], corner[1]}, {corner[2], corner[3]}};
    if (t.view.width() > 2 * kMaxTraceCoordinate || t.view.height() > 2 * kMaxTraceCoordinate)
      r.fail("the view is larger than any run's");
    const auto& b = h.at("body");
    n_robots = b.at("robots").get<std::size_t>();
    n_blocks = b.at("blocks").get<std::size_t>();
    n_sides = b.at("sides").get<std::size_t>();
    n_sites = b.at("sites").get<std::size_t>();
    if (version >= 2) n_removals = b.at("removals").get<std::size_t>();
    if (version >= 3) {
      n_messages = b.at("messages").get<std::size_t>();
      n_give_ups = b.at("give_ups").get<std::size_t>();
    }
  } catch (const nlohmann::json::exception& e) {
    r.fail(std::string("bad header: ") + e.what());
  }
  // each section lies within the body (so that their sum cannot wrap round to the body's size),
  // and together they fill it
  const std::array<std::size_t, 7> section = {n_robots, n_blocks, n_sides, n_sites, n_removals, n_messages, n_give_ups};
  std::uint64_t sum = 0;
  for (const std::size_t n : section) {
    if (n > raw_size) r.fail("section sizes do not add up");
    sum += n;
  }
  if (sum != raw_size) r.fail("section sizes do not add up");
  // a frame takes a byte of site count and a byte a robot at least: no more frames and robots
  // than the body has room for (the decoded trace and its playback are allocated from them)
  if (static_cast<std::uint64_t>(t.frames) > n_sites) r.fail("more frames than the sites section holds");
  if (version >= 3 &&
      (static_cast<std::uint64_t>(t.frames) > n_messages || static_cast<std::uint64_t>(t.frames) > n_give_ups))
    r.fail("more frames than the message and give-up sections hold");
  if (t.robot_count > 0 && static_cast<std::uint64_t>(t.frames) > n_robots / static_cast<std::uint64_t>(t.robot_count))
    r.fail("more robots and frames than the robot stream holds");
  // body
  const std::string body = inflate_bytes(packed, raw_size, r);
  t.robot_stream.assign(body.begin(), body.begin() + static_cast<std::ptrdiff_t>(n_robots));
  Reader blocks(std::string_view(body).substr(n_robots, n_blocks), where);
  const std::uint64_t nb = blocks.varint();
  if (nb > n_blocks) blocks.fail("too many blocks");
  std::int64_t frame = 0;
  for (std::uint64_t i = 0; i < nb; ++i) {
    BlockEvent e;
    frame += static_cast<std::int64_t>(blocks.varint());
    e.frame = frame;
    e.cell.x = blocks.coordinate();
    e.cell.y = blocks.coordinate();
    e.robot = static_cast<std::int32_t>(blocks.varint()) - 1;
    if (e.frame >= t.frames || e.robot >= t.robot_count) blocks.fail("block event out of range");
    t.blocks.push_back(e);
  }
  Reader sides(std::string_view(body).substr(n_robots + n_blocks, n_sides), where);
  const std::uint64_t ns = sides.varint();
  if (ns > n_sides) sides.fail("too many side events");
  frame = 0;
  for (std::uint64_t i = 0; i < ns; ++i) {
    SideEvent e;
    frame += static_cast<std::int64_t>(sides.varint());
    e.frame = frame;
    const std::uint64_t block = sides.varint();
    const std::uint8_t ds = sides.byte();
    if (block >= t.blocks.size() || e.frame >= t.frames || ds >= 16) sides.fail("side event out of range");
    e.block = static_cast<std::uint32_t>(block);
    e.dir = lattice::dir_from_index(ds >> 2);
    e.state = static_cast<world::SideState>(ds & 3U);
    t.sides.push_back(e);
  }
  Reader sites(std::string_view(body).substr(n_robots + n_blocks + n_sides, n_sites), where);
  std::int64_t s = 0;
  for (std::int64_t f = 0; f < t.frames; ++f) {
    s += sites.zigzag();
    if (s < 0 || s > std::numeric_limits<std::int32_t>::max()) sites.fail("site count out of range");
    t.sites.push_back(static_cast<std::int32_t>(s));
  }
  Reader removals(std::string_view(body).substr(n_robots + n_blocks + n_sides + n_sites, n_removals), where);
  if (n_removals > 0) {
    const std::uint64_t nr = removals.varint();
    if (nr > n_removals) removals.fail("too many removals");
    frame = 0;
    for (std::uint64_t i = 0; i < nr; ++i) {
      frame += static_cast<std::int64_t>(removals.varint());
      const std::uint64_t block = removals.varint();
      if (block >= t.blocks.size() || frame >= t.frames || frame <= t.blocks[block].frame ||
          t.blocks[block].removed >= 0)
        removals.fail("removal out of range");
      t.blocks[block].removed = frame;
      t.has_removals = true;
    }
  }
  // version 3: messages in flight and give-ups at each frame, never below zero
  const std::size_t counts_at = n_robots + n_blocks + n_sides + n_sites + n_removals;
  Reader messages(std::string_view(body).substr(counts_at, n_messages), where);
  Reader give_ups(std::string_view(body).substr(counts_at + n_messages, n_give_ups), where);
  if (version >= 3) {
    const auto read_counts = [&](Reader& in, std::vector<std::int64_t>& out, const char* what) {
      out.reserve(static_cast<std::size_t>(t.frames));
      std::int64_t v = 0;
      for (std::int64_t f = 0; f < t.frames; ++f) {
        const std::int64_t d = in.zigzag();
        if ((d > 0 && v > kMaxTraceCount - d) || v + d < 0) in.fail(std::string(what) + " out of range");
        v += d;
        out.push_back(v);
      }
    };
    read_counts(messages, t.messages_in_flight, "messages in flight");
    read_counts(give_ups, t.give_ups, "give-up count");
  }
  if (!blocks.done() || !sides.done() || !sites.done() || !removals.done() || !messages.done() || !give_ups.done())
    r.fail("trailing bytes in a section");
  // the robot stream must hold exactly one code per robot per frame
  std::size_t pos = 0;
  for (std::int64_t f = 0; f < t.frames; ++f)
    if (!skip_robot_frame(t.robot_stream, pos, t.robot_count, version))
      r.fail("robot stream malformed at frame " + std::to_string(f));
  if (pos != t.robot_stream.size()) r.fail("robot stream has trailing bytes");
  return t;
}

Trace read_trace_file(const std::string& path) {
  // a trace is a regular file of bounded size: not a folder, not /dev/zero
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    if (!std::filesystem::exists(path, ec)) throw TraceError(path + ": cannot read: No such file or directory");
    throw TraceError(path + ": cannot read: not a regular file");
  }
  if (std::filesystem::file_size(path, ec) > kMaxTraceFileBytes)
    throw TraceError(path + ": cannot read: larger than " + std::to_string(kMaxTraceFileBytes >> 20) + " MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TraceError(path + ": cannot read: " + std::strerror(errno));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw TraceError(path + ": cannot read: " + std::strerror(errno));
  return decode_trace(bytes, path);
}

}  // namespace swarmbuild::render
