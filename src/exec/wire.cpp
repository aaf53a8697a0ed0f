#include "exec/wire.h"

#include <cstring>
#include <limits>
#include <type_traits>

namespace evovox::exec::wire {

namespace {

// Appends fields to a message, as wire.h describes them.
class Writer {
 public:
  template <class T>
  Writer& put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    append(&v, sizeof v);
    return *this;
  }
  Writer& put_doubles(const std::vector<double>& v) {
    put(count(v.size()));
    append(v.data(), v.size() * sizeof(double));
    return *this;
  }
  Writer& put_string(const std::string& s) {
    put(count(s.size()));
    append(s.data(), s.size());
    return *this;
  }
  Bytes take() { return std::move(bytes_); }

 private:
  static std::uint32_t count(std::size_t n) {
    if (n > std::numeric_limits<std::uint32_t>::max()) {
      throw WireError("a message field of " + std::to_string(n) + " elements is too long to send");
    }
    return static_cast<std::uint32_t>(n);
  }
  void append(const void* p, std::size_t n) {
    const char* c = static_cast<const char*>(p);
    bytes_.insert(bytes_.end(), c, c + n);
  }
  Bytes bytes_;
};

// Reads the fields of one message, checking each against the bytes that are left first.
class Reader {
 public:
  Reader(const Bytes& bytes, const char* what) : bytes_(bytes), what_(what) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    take(&v, sizeof v);
    return v;
  }
  bool get_flag() { return get<std::uint8_t>() != 0; }
  std::vector<double> get_doubles() {
    const auto n = get<std::uint32_t>();
    need(n * sizeof(double));  // before allocating: a wrong count must not reserve gigabytes
    std::vector<double> v(n);
    take(v.data(), n * sizeof(double));
    return v;
  }
  std::string get_string() {
    const auto n = get<std::uint32_t>();
    need(n);
    std::string s(n, '\0');
    take(s.data(), n);
    return s;
  }
  // Refuses a message with bytes after its last field.
  void finish() const {
    if (at_ != bytes_.size()) {
      fail("has " + std::to_string(bytes_.size() - at_) + " byte(s) left over after its last field");
    }
  }

 private:
  void need(std::size_t n) const {
    if (bytes_.size() - at_ < n) {
      fail("was cut short: " + std::to_string(n) + " more byte(s) needed at byte " + std::to_string(at_));
    }
  }
  void take(void* out, std::size_t n) {
    need(n);
    if (n) std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw WireError(std::string(what_) + " of " + std::to_string(bytes_.size()) + " bytes " + why);
  }
  const Bytes& bytes_;
  const char* what_;
  std::size_t at_ = 0;
};

}  // namespace

Bytes encode_setup(const std::string& config) { return Bytes(config.begin(), config.end()); }

std::string decode_setup(const Bytes& bytes) { return std::string(bytes.begin(), bytes.end()); }

Bytes encode_ready(int threads) { return Writer().put(static_cast<std::int32_t>(threads)).take(); }

int decode_ready(const Bytes& bytes) {
  Reader r(bytes, "a ready message");
  const auto threads = r.get<std::int32_t>();
  r.finish();
  return threads;
}

Bytes encode_failed(const std::string& why) { return Writer().put_string(why).take(); }

std::string decode_failed(const Bytes& bytes) {
  Reader r(bytes, "a failure message");
  std::string why = r.get_string();
  r.finish();
  return why;
}

Bytes encode_job(const JobMessage& m) {
  Writer w;
  w.put(m.id).put(m.batch);
  w.put(static_cast<std::int32_t>(m.job.problem)).put(static_cast<std::int32_t>(m.job.objective));
  w.put(m.job.key).put_doubles(m.job.genes);
  return w.take();
}

JobMessage decode_job(const Bytes& bytes) {
  Reader r(bytes, "a job message");
  JobMessage m;
  m.id = r.get<std::uint64_t>();
  m.batch = r.get<std::uint64_t>();
  m.job.problem = r.get<std::int32_t>();
  m.job.objective = r.get<std::int32_t>();
  m.job.key = r.get<std::uint64_t>();
  m.job.genes = r.get_doubles();
  r.finish();
  return m;
}

// After the id, a flag: 1, the job failed, and its message follows; 0, its Evaluation follows.
Bytes encode_result(const ResultMessage& m) {
  Writer w;
  w.put(m.id).put(static_cast<std::uint8_t>(m.failed ? 1 : 0));
  if (m.failed) return w.put_string(m.error).take();
  const Evaluation& e = m.evaluation;
  w.put(static_cast<std::uint8_t>(e.diverged)).put(e.voxel_steps).put_doubles(e.values).put_string(e.reason);
  return w.take();
}

ResultMessage decode_result(const Bytes& bytes) {
  Reader r(bytes, "a result message");
  ResultMessage m;
  m.id = r.get<std::uint64_t>();
  m.failed = r.get_flag();
  if (m.failed) {
    m.error = r.get_string();
  } else {
    m.evaluation.diverged = r.get_flag();
    m.evaluation.voxel_steps = r.get<std::uint64_t>();
    m.evaluation.values = r.get_doubles();
    m.evaluation.reason = r.get_string();
  }
  r.finish();
  return m;
}

}  // namespace evovox::exec::wire
