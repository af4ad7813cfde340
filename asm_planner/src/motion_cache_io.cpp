// MotionEdgeEvaluator's cache to and from a file (plan files that carry their search's
// evaluations). Doubles are written as hexadecimal floats, so that a loaded entry is bit for bit
// the one that was computed; strings are length-prefixed (reasons hold spaces).
#include <cinttypes>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "asm_planner/file_io.h"
#include "asm_planner/goal_parser.h"
#include "motion_cost_impl.h"

namespace asm_planner
{
using namespace motion_detail;

namespace
{
constexpr const char* MAGIC = "asm_planner_evaluations 1";

std::string hexDouble(double v)
{
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

uint64_t fnv1a(const std::string& s)
{
  uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : s)
  {
    h ^= ch;
    h *= 1099511628211ull;
  }
  return h;
}

class Writer
{
 public:
  explicit Writer(std::ostream& out) : out_(out) {}
  Writer& num(double v)
  {
    out_ << ' ' << hexDouble(v);
    return *this;
  }
  Writer& integer(long long v)
  {
    out_ << ' ' << v;
    return *this;
  }
  Writer& str(const std::string& s)
  {
    out_ << ' ' << s.size() << ':' << s;
    return *this;
  }
  Writer& pose(const Pose2D& p) { return num(p.x).num(p.y).num(p.yaw); }
  Writer& path(const std::vector<Pose2D>& path)
  {
    integer(static_cast<long long>(path.size()));
    for (const Pose2D& p : path)
      pose(p);
    return *this;
  }
  Writer& crane(const CraneStep& c)
  {
    return integer(c.needed).integer(c.component).pose(c.hook).num(c.dx).num(c.dy);
  }
  Writer& key(const Key& k)
  {
    integer(k.a).integer(k.b).integer(k.c).integer(static_cast<long long>(k.state.size()));
    for (Word w : k.state)
    {
      char buf[24];
      std::snprintf(buf, sizeof buf, " %" PRIx64, static_cast<uint64_t>(w));
      out_ << buf;
    }
    return *this;
  }
  void end() { out_ << '\n'; }

 private:
  std::ostream& out_;
};

/// Reads what Writer wrote; every failure says at which line.
class Reader
{
 public:
  /// Reads `text` from `pos`, which is on line `line`.
  Reader(const std::string& text, std::size_t pos, int line) : s_(text), pos_(pos), line_(line) {}
  int line() const { return line_; }
  bool token(std::string& t)
  {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_])))
      if (s_[pos_++] == '\n')
        ++line_;
    const std::size_t start = pos_;
    while (pos_ < s_.size() && !std::isspace(static_cast<unsigned char>(s_[pos_])))
      ++pos_;
    t = s_.substr(start, pos_ - start);
    return !t.empty();
  }
  bool num(double& v)
  {
    std::string t;
    if (!token(t))
      return false;
    char* end = nullptr;
    v = std::strtod(t.c_str(), &end);
    return end && *end == '\0';
  }
  bool integer(long long& v)
  {
    std::string t;
    if (!token(t))
      return false;
    char* end = nullptr;
    v = std::strtoll(t.c_str(), &end, 10);
    return end && *end == '\0';
  }
  bool integer(int& v)
  {
    long long w = 0;
    if (!integer(w) || w < INT32_MIN || w > INT32_MAX)
      return false;
    v = static_cast<int>(w);
    return true;
  }
  bool flag(bool& v)
  {
    long long w = 0;
    if (!integer(w) || (w != 0 && w != 1))
      return false;
    v = w == 1;
    return true;
  }
  bool str(std::string& v)
  {
    while (pos_ < s_.size() && s_[pos_] == ' ')
      ++pos_;
    const std::size_t colon = s_.find(':', pos_);
    if (colon == std::string::npos)
      return false;
    char* end = nullptr;
    const unsigned long long n = std::strtoull(s_.c_str() + pos_, &end, 10);
    if (end != s_.c_str() + colon || colon + 1 + n > s_.size())
      return false;
    v = s_.substr(colon + 1, n);
    for (char ch : v)
      line_ += ch == '\n';
    pos_ = colon + 1 + n;
    return true;
  }
  bool pose(Pose2D& p) { return num(p.x) && num(p.y) && num(p.yaw); }
  bool path(std::vector<Pose2D>& path)
  {
    long long n = 0;
    if (!integer(n) || n < 0 || n > 100000)
      return false;
    path.resize(static_cast<std::size_t>(n));
    for (Pose2D& p : path)
      if (!pose(p))
        return false;
    return true;
  }
  bool crane(CraneStep& c)
  {
    return flag(c.needed) && integer(c.component) && pose(c.hook) && num(c.dx) && num(c.dy);
  }
  bool key(Key& k, int words)
  {
    long long n = 0;
    if (!integer(k.a) || !integer(k.b) || !integer(k.c) || !integer(n) || n != words)
      return false;
    k.state.resize(static_cast<std::size_t>(n));
    for (Word& w : k.state)
    {
      std::string t;
      if (!token(t))
        return false;
      char* end = nullptr;
      w = static_cast<Word>(std::strtoull(t.c_str(), &end, 16));
      if (!end || *end != '\0')
        return false;
    }
    return true;
  }

 private:
  const std::string& s_;
  std::size_t pos_;
  int line_;
};
}  // namespace

std::string MotionEdgeEvaluator::evaluationsFingerprint() const
{
  const MotionCostOptions& o = impl_->options;
  const DriveOptions& d = o.drive;
  // What the evaluations depend on: the geometry and the robots, and of the planner options only
  // the manipulation cost (the seed is the options'), not the file's name, path or time limit.
  GoalSpec goal = impl_->model.goal();
  goal.name.clear();
  goal.source.clear();
  PlannerOptionsSpec planner;
  planner.manipulation_cost = goal.planner.manipulation_cost;
  goal.planner = planner;
  std::ostringstream s;
  s.precision(std::numeric_limits<double>::max_digits10);  // options differing anywhere differ
  s << "goal " << std::hex << fnv1a(goalToYaml(goal)) << std::dec << " seed " << o.seed
    << " clearance_soft " << o.clearance_soft << " clearance_weight " << o.clearance_weight
    << " brace_cost " << o.brace_cost << " reposition_cost " << o.reposition_cost
    << " misalignment " << o.misalignment << " resolution " << d.resolution << " max_iterations "
    << d.max_iterations << " clearance_step " << d.clearance_step << " clearance_cap "
    << d.clearance_cap << " grid_resolution " << d.grid_resolution << " skid_steer " << d.skid_steer
    << " max_reverse " << d.max_reverse << " dock_distance " << d.dock_distance << " drive_margin "
    << d.drive_margin << " margin_exempt_radius " << d.margin_exempt_radius << " escape_distance "
    << d.escape_distance << " escape_overlap " << d.escape_overlap;
  if (d.fixed_clearance > 0.0)  // off: the fingerprint of the files written before it existed
    s << " fixed_clearance " << d.fixed_clearance;
  if (d.sweep_tolerance > 0.0)  // off: the fingerprint of the files written before it existed
    s << " sweep_tolerance " << d.sweep_tolerance;
  if (d.lattice_states > 0)  // off: the fingerprint of the files written before it existed
    s << " lattice_states " << d.lattice_states;
  if (d.lattice_states > 0 && d.lattice_observed_only)
    s << " lattice_observed_only 1";
  if (d.drive_margin && !d.tight_against_structure)
    s << " tight_against_structure 0";
  return s.str();
}

Outcome MotionEdgeEvaluator::saveEvaluations(const std::string& path) const
{
  std::ostringstream text;
  std::size_t edge_count = 0, drive_count = 0;
  {
    std::shared_lock<std::shared_mutex> world_lock(impl_->world_mutex);
    if (!impl_->observed.empty())
      return Outcome::failure(
          StatusCode::INVALID_REQUEST,
          "evaluations file " + path + ": not written, the evaluator knows observed obstacles");
    std::lock_guard<std::mutex> lock(impl_->cache_mutex);
    text << MAGIC << '\n' << evaluationsFingerprint() << '\n';
    edge_count = impl_->edges.size();
    drive_count = impl_->drives.size();
    text << "edges " << edge_count << '\n';
    Writer w(text);
    for (const auto& [key, entry] : impl_->edges)
    {
      const EdgeCost& e = entry.cost;
      w.key(key).integer(entry.sampled).integer(e.feasible).num(e.cost).num(e.drive_to_storage);
      w.num(e.drive_to_install).num(e.manipulation).num(e.clearance).str(e.failed_subtask);
      w.str(e.reason).path(e.retrieve_path).path(e.install_path).crane(e.brace);
      w.crane(e.reposition).end();
    }
    text << "drives " << drive_count << '\n';
    for (const auto& [key, d] : impl_->drives)
    {
      w.key(key).integer(d.found).integer(d.sampled).integer(d.sampling_failed).num(d.length);
      w.num(d.clearance).num(d.seconds).str(d.reason).path(d.path).end();
    }
    text << "end\n";
  }
  std::string error;
  if (!writeFileWhole(path, text.str(), error))
    return Outcome::failure(StatusCode::INVALID_REQUEST, "evaluations file: " + error);
  return Outcome::success("wrote " + std::to_string(edge_count) + " edge and " +
                          std::to_string(drive_count) + " drive evaluations to " + path);
}

Outcome MotionEdgeEvaluator::loadEvaluations(const std::string& path)
{
  auto fail = [&path](const std::string& why) {
    return Outcome::failure(StatusCode::INVALID_REQUEST, "evaluations file " + path + ": " + why);
  };
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return fail("cannot be read");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  const std::size_t first = text.find('\n');
  const std::size_t second = first == std::string::npos ? first : text.find('\n', first + 1);
  if (second == std::string::npos || text.compare(0, first, MAGIC) != 0)
    return fail("not an evaluations file (its first line must be '" + std::string(MAGIC) + "')");
  const std::string fingerprint = text.substr(first + 1, second - first - 1);
  if (fingerprint != evaluationsFingerprint())
    return fail("made for another goal or other motion options:\n  the file: " + fingerprint +
                "\n  this evaluator: " + evaluationsFingerprint());
  Reader r(text, second + 1, 3);
  std::string t;
  const int words = wordsFor(impl_->model);
  const int n = impl_->model.size();
  std::vector<std::pair<Key, EdgeEntry>> edges;
  std::vector<std::pair<Key, DriveResult>> drives;
  long long count = 0;
  auto bad = [&](const char* what)
  { return fail("line " + std::to_string(r.line()) + ": " + what + " is malformed"); };
  if (!r.token(t) || t != "edges" || !r.integer(count) || count < 0)
    return bad("the edge count");
  for (long long i = 0; i < count; ++i)
  {
    Key k;
    EdgeEntry entry;
    EdgeCost& e = entry.cost;
    if (!r.key(k, words) || k.a < 0 || k.a >= n || !r.flag(entry.sampled) || !r.flag(e.feasible) ||
        !r.num(e.cost) || !r.num(e.drive_to_storage) || !r.num(e.drive_to_install) ||
        !r.num(e.manipulation) || !r.num(e.clearance) || !r.str(e.failed_subtask) ||
        !r.str(e.reason) || !r.path(e.retrieve_path) || !r.path(e.install_path) ||
        !r.crane(e.brace) || !r.crane(e.reposition))
      return bad("an edge entry");
    edges.emplace_back(std::move(k), std::move(entry));
  }
  if (!r.token(t) || t != "drives" || !r.integer(count) || count < 0)
    return bad("the drive count");
  for (long long i = 0; i < count; ++i)
  {
    Key k;
    DriveResult d;
    if (!r.key(k, words) || !r.flag(d.found) || !r.flag(d.sampled) || !r.flag(d.sampling_failed) ||
        !r.num(d.length) || !r.num(d.clearance) || !r.num(d.seconds) || !r.str(d.reason) ||
        !r.path(d.path))
      return bad("a drive entry");
    drives.emplace_back(std::move(k), std::move(d));
  }
  if (!r.token(t) || t != "end" || r.token(t))
    return bad("the end (a truncated or extended file)");

  std::shared_lock<std::shared_mutex> world_lock(impl_->world_mutex);
  if (!impl_->observed.empty())
    return fail("not loaded, the evaluator already knows observed obstacles");
  std::lock_guard<std::mutex> lock(impl_->cache_mutex);
  for (auto& [k, entry] : edges)
    impl_->edges.emplace(std::move(k), std::move(entry));
  for (auto& [k, d] : drives)
    impl_->drives.emplace(std::move(k), std::move(d));
  return Outcome::success("loaded " + std::to_string(edges.size()) + " edge and " +
                          std::to_string(drives.size()) + " drive evaluations from " + path);
}

Outcome loadPlanEvaluations(const Plan& plan, const std::string& plan_path,
                            MotionEdgeEvaluator* motion)
{
  if (plan.evaluations.empty())
    return Outcome::success("");
  if (!motion)
    return Outcome::failure(StatusCode::INVALID_REQUEST,
                            "plan file " + plan_path + " names evaluations (" + plan.evaluations +
                                "), which only the motion cost model uses");
  std::filesystem::path e(plan.evaluations);
  if (e.is_relative())
    e = std::filesystem::path(plan_path).parent_path() / e;
  return motion->loadEvaluations(e.string());
}

}  // namespace asm_planner
