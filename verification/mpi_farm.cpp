#include "verification/mpi_farm.hpp"

#if HYDRO_MPI
#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string_view>
#include <thread>

#include "solver/child_process.hpp"
#include "solver/families.hpp"
#include "solver/interrupt.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/io/snapshot.hpp"
#include "verification/converged.hpp"
#include "verification/results.hpp"
#endif

namespace hydro::verification {

#if HYDRO_MPI

namespace {

using json = nlohmann::json;

/// The messages of the farm. Rank 0 sends point, file (a reference file for a worker
/// without the output folder), abandon (drop the running point) and stop; a worker sends
/// ready (once), result, gone (it leaves: why) and, after stop, bye.
enum Tag : int { ready = 1, point, result, gone, stop, abandon, file, bye, body };

struct Message {
  int from = 0;
  int tag = 0;
  std::string bytes;
};

constexpr std::size_t chunk = std::size_t{1} << 30;  // MPI counts are int

/// A message: its size with its tag, then its bytes in chunks (tag body).
void send(int to, int tag, std::string_view bytes = {}) {
  const std::uint64_t size = bytes.size();
  MPI_Send(&size, 1, MPI_UINT64_T, to, tag, MPI_COMM_WORLD);
  for (std::size_t at = 0; at < bytes.size(); at += chunk)
    MPI_Send(bytes.data() + at, static_cast<int>(std::min(chunk, bytes.size() - at)), MPI_BYTE, to,
             body, MPI_COMM_WORLD);
}

/// The next message from `from` (MPI_ANY_SOURCE: anyone) if one has arrived.
std::optional<Message> poll(int from, int tag = MPI_ANY_TAG) {
  int arrived = 0;
  MPI_Status status;
  MPI_Iprobe(from, tag, MPI_COMM_WORLD, &arrived, &status);
  if (!arrived) return std::nullopt;
  Message m{status.MPI_SOURCE, status.MPI_TAG, {}};
  std::uint64_t size = 0;
  MPI_Recv(&size, 1, MPI_UINT64_T, m.from, m.tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  m.bytes.resize(size);
  for (std::size_t at = 0; at < m.bytes.size(); at += chunk)
    MPI_Recv(m.bytes.data() + at, static_cast<int>(std::min(chunk, m.bytes.size() - at)), MPI_BYTE,
             m.from, body, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return m;
}

/// Waits for a message by polling with short sleeps: a blocking MPI receive spins on a
/// core, which on an oversubscribed node takes it from the runs. Throws Interrupted on a stop
/// request when `interruptible`.
Message wait_for(int from, bool interruptible) {
  auto pause = std::chrono::microseconds(50);
  for (;;) {
    if (interruptible) throw_if_interrupted();
    if (auto m = poll(from)) return std::move(*m);
    std::this_thread::sleep_for(pause);
    pause = std::min(2 * pause, std::chrono::microseconds(1000));
  }
}

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// What a worker sends for a point: 'r', the record's JSON, a newline, then the snapshot's
/// bytes if it travels; or 'e' and an error that ends the sweep (exit 3 on rank 0).
std::string record_message(const RunRecord& rec, const std::string& image = {}) {
  std::string m = "r";  // appended piecewise: GCC 12 warns on "r" + string (-Wrestrict)
  m += to_json(rec).dump();
  m += '\n';
  m += image;
  return m;
}

/// An error message for rank 0: 'e', then the error.
std::string error_message(const std::string& what) {
  std::string m = "e";
  m += what;
  return m;
}

}  // namespace

struct MpiFarm::State {
  int rank = 0, ranks = 1;
  // A worker's stderr, held back until it serves (its command-line errors are rank 0's too).
  std::streambuf* real_cerr = nullptr;
  std::ostringstream held;
  bool stopped = false;           ///< a worker: rank 0 said stop
  bool left = false;              ///< a worker: it said gone
  std::filesystem::path scratch;  ///< a worker with --no-shared-fs: its own output folder
  // Rank 0: each worker's state, over all the cases of the command line.
  enum class WorkerState { starting, idle, busy, gone };
  std::vector<WorkerState> workers;
  std::map<int, std::set<std::string>> reference_sent;  ///< --no-shared-fs: cases per worker

  void dispatch(const Case& c, std::span<const SweepPoint> points,
                const std::filesystem::path& folder, bool shared_fs, const OnFinished& on_finished,
                std::ostream& log);
};

namespace {

/// A worker's view of one case: what running its points needs, prepared at its first point.
struct CaseOnWorker {
  Case c;
  std::filesystem::path folder;
  std::map<std::string, SweepPoint> points;
  Reference reference;
  Scheme scheme;
};

/// A worker rank's runs, done in a child process (ChildProcess) that lives from one point to
/// the next: a run that crashes, is killed or outlives its wall limit takes only that child
/// with it, and the next point forks a new one. The child prepares each case at its first
/// point (its reference, its sweep's points) and keeps it.
class Worker {
 public:
  Worker(int rank, const std::vector<Case>& cases, const VerifyOptions& options,
         std::filesystem::path out)
      : rank_(rank),
        cases_(cases),
        options_(options),
        out_(std::move(out)),
        runner_([this](const std::string& message) { return run_here(message); }) {}

  /// Runs the point of a `point` message; returns the result message, or "" when rank 0
  /// abandoned it meanwhile.
  std::string run(const std::string& message) {
    const json j = json::parse(message);
    const std::string case_name = j.at("case"), id = j.at("id");
    const auto c = std::find_if(cases_.begin(), cases_.end(),
                                [&](const Case& k) { return k.name == case_name; });
    const double limit = c != cases_.end() ? c->limits.wall_seconds : RunLimits{}.wall_seconds;
    const auto start = std::chrono::steady_clock::now();
    bool abandoned = false;
    const ChildOutcome out = runner_.call(
        message,
        limit + 30,  // the run itself fails "timed out" past `limit`; this is the backstop
        [&] {
          const auto m = poll(0, abandon);  // a stop message stays for the serve loop
          int stop_arrived = 0;
          MPI_Iprobe(0, stop, MPI_COMM_WORLD, &stop_arrived, MPI_STATUS_IGNORE);
          abandoned = m.has_value() || stop_arrived != 0;
          return abandoned;
        });
    if (out.bytes) return *out.bytes;
    if (abandoned) return "";
    RunRecord rec;
    rec.id = id;
    rec.status = Status::failed;
    std::ostringstream reason;
    reason << "its process " << out.why << " on " << where();
    if (out.why.starts_with("was still running"))
      reason << " (limits.wall_seconds = " << limit << ')';
    rec.reason = reason.str();
    rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rec.cpu_s = out.cpu_s;
    return record_message(rec);
  }

  /// Places a reference file that rank 0 sent ("CASE/reference/NAME\n" then its bytes).
  void place(const std::string& message) {
    const auto newline = message.find('\n');
    const auto path = out_ / message.substr(0, newline);
    std::filesystem::create_directories(path.parent_path());
    io::write_atomic(path, std::string_view(message).substr(newline + 1));
  }

 private:
  std::string where() const { return "rank " + std::to_string(rank_); }

  /// In the child: the point's run, its record and (when it travels) its snapshot.
  std::string run_here(const std::string& message) {
    try {
      const json j = json::parse(message);
      const std::string case_name = j.at("case"), id = j.at("id");
      CaseOnWorker& w = prepared(case_name);
      const auto it = w.points.find(id);
      if (it == w.points.end())
        throw Error(where() + ": run " + id + " is not in its sweep of case " + case_name +
                    " (every rank must be given the same command line and case files)");
      const int threads = options_.threads > 0 ? options_.threads : 1;
      Snapshot snap;
      RunRecord rec = run_point(w.c, it->second, w.scheme, w.reference, threads, true, &snap);
      std::string image;
      if (options_.snapshots && snap.size() > 0) {
        rec.snapshot = "runs/" + rec.id + ".hdf5";
        const auto path = w.folder / rec.snapshot;
        if (options_.shared_fs)
          io::write_snapshot(snap, path);
        else
          image = io::snapshot_image(snap, path);
      }
      return record_message(rec, image);
    } catch (const std::exception& e) {
      return error_message(where() + ": " + e.what());
    }
  }

  CaseOnWorker& prepared(const std::string& name) {
    auto& slot = prepared_[name];
    if (slot) return *slot;
    const auto it =
        std::find_if(cases_.begin(), cases_.end(), [&](const Case& c) { return c.name == name; });
    if (it == cases_.end())
      throw Error("no case '" + name + "' on its command line (every rank must be given the " +
                  "same command line and case files)");
    auto w = std::make_unique<CaseOnWorker>();
    w->c = *it;
    w->folder = out_ / name;
    if (options_.shared_fs && !std::filesystem::is_directory(w->folder / "runs"))
      throw Error("it does not see the output folder " + w->folder.string() +
                  " (on nodes that do not share it, give --no-shared-fs)");
    std::filesystem::create_directories(w->folder / "runs");
    if (w->c.reference == "converged-grid") {
      // Rank 0 computed it before the first point; this rank only loads it.
      const Scheme refuse = [&](const RunConfig&) -> RunResult {
        throw Error("the converged reference is missing from " +
                    (w->folder / "reference").string());
      };
      std::ostringstream quiet;
      w->c.converged = converged_reference(w->c, w->folder, refuse, quiet);
    }
    for (auto& p : expand(w->c, options_.overrides)) w->points.emplace(p.id, p);
    w->reference = make_reference(w->c);
    w->scheme = case_scheme(w->c, w->folder, run_method);
    slot = std::move(w);
    return *slot;
  }

  int rank_;
  const std::vector<Case>& cases_;
  const VerifyOptions& options_;
  std::filesystem::path out_;
  std::map<std::string, std::unique_ptr<CaseOnWorker>> prepared_;  ///< the child's
  ChildProcess runner_;
};

}  // namespace

void MpiFarm::State::dispatch(const Case& c, std::span<const SweepPoint> points,
                              const std::filesystem::path& folder, bool shared_fs,
                              const OnFinished& on_finished, std::ostream& log) {
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<double> cost(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) cost[i] = estimated_cost(c, points[i]);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  std::size_t next = 0, to_do = points.size();
  std::map<int, std::size_t> running;  // worker -> index of its point
  auto finish = [&](std::size_t i, RunRecord rec, int worker) {
    rec.choice = points[i].choice;
    rec.rank = worker;
    on_finished(i, rec, Snapshot{});
    --to_do;
  };
  try {
    while (to_do > 0) {
      for (int w = 1; w < ranks && next < order.size(); ++w) {
        if (workers[w] != WorkerState::idle) continue;
        if (!shared_fs && c.converged && reference_sent[w].insert(c.name).second)
          for (const auto& e : std::filesystem::directory_iterator(folder / "reference"))
            send(w, file,
                 c.name + "/reference/" + e.path().filename().string() + "\n" +
                     file_bytes(e.path()));
        const std::size_t i = order[next++];
        send(w, point, json{{"case", c.name}, {"id", points[i].id}}.dump());
        running[w] = i;
        workers[w] = WorkerState::busy;
      }
      if (std::count(workers.begin() + 1, workers.end(), WorkerState::gone) == ranks - 1)
        throw EnvironmentError("every MPI worker rank has left (" + std::to_string(to_do) +
                               " runs not done; rerun to do them)");
      const Message m = wait_for(MPI_ANY_SOURCE, true);
      const auto it = running.find(m.from);
      if (m.tag == ready) {
        workers[m.from] = WorkerState::idle;
      } else if (m.tag == result && it != running.end()) {
        const std::size_t i = it->second;
        if (m.bytes.starts_with('e')) throw EnvironmentError(m.bytes.substr(1));
        const auto newline = m.bytes.find('\n');
        RunRecord rec = record_from_json(json::parse(m.bytes.substr(1, newline - 1)));
        if (rec.id != points[i].id) continue;  // a point abandoned earlier
        running.erase(it);
        workers[m.from] = WorkerState::idle;
        if (newline + 1 < m.bytes.size())
          io::write_atomic(folder / rec.snapshot, std::string_view(m.bytes).substr(newline + 1));
        finish(i, std::move(rec), m.from);
      } else if (m.tag == gone) {
        workers[m.from] = WorkerState::gone;
        log << "rank " << m.from << " left: " << (m.bytes.empty() ? "no reason given" : m.bytes)
            << '\n';
        if (it == running.end()) continue;
        RunRecord rec;
        rec.id = points[it->second].id;
        rec.status = Status::failed;
        rec.reason = "its worker, rank " + std::to_string(m.from) + ", left: " + m.bytes;
        const std::size_t i = it->second;
        running.erase(it);
        finish(i, std::move(rec), m.from);
      }
    }
  } catch (...) {
    for (const auto& [w, i] : running) {
      send(w, abandon);
      workers[w] = WorkerState::idle;  // a late result of it is recognised by its run id
    }
    throw;
  }
}

MpiFarm::MpiFarm(std::unique_ptr<State> state) : state_(std::move(state)) {}

std::unique_ptr<MpiFarm> MpiFarm::join(int& argc, char**& argv) {
  const bool launched =
      std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
  if (!launched) return nullptr;
  MPI_Init(&argc, &argv);
  auto s = std::make_unique<State>();
  MPI_Comm_rank(MPI_COMM_WORLD, &s->rank);
  MPI_Comm_size(MPI_COMM_WORLD, &s->ranks);
  if (s->ranks < 2) {
    MPI_Finalize();
    return nullptr;
  }
  if (s->rank == 0)
    s->workers.assign(static_cast<std::size_t>(s->ranks), State::WorkerState::starting);
  else
    s->real_cerr = std::cerr.rdbuf(s->held.rdbuf());
  return std::unique_ptr<MpiFarm>(new MpiFarm(std::move(s)));
}

MpiFarm::~MpiFarm() {
  State& s = *state_;
  if (s.rank == 0) {
    for (int w = 1; w < s.ranks; ++w) send(w, stop);
    for (int byes = 0; byes < s.ranks - 1;)  // receiving all that is still on its way
      if (wait_for(MPI_ANY_SOURCE, false).tag == bye) ++byes;
  } else {
    if (s.real_cerr) std::cerr.rdbuf(s.real_cerr);
    if (!s.left && !s.stopped) send(0, gone, s.held.str());  // it did not serve (an error?)
    while (!s.stopped)
      if (wait_for(0, false).tag == stop) s.stopped = true;
    send(0, bye);
    if (!s.scratch.empty()) {
      std::error_code ignored;
      std::filesystem::remove_all(s.scratch, ignored);
    }
  }
  MPI_Finalize();
}

int MpiFarm::rank() const {
  return state_->rank;
}

int MpiFarm::ranks() const {
  return state_->ranks;
}

PointFarm MpiFarm::dispatcher(const VerifyOptions& options, std::ostream& log) {
  const int threads = options.threads > 0 ? options.threads : 1;
  PointFarm farm;
  farm.where = std::to_string(state_->ranks - 1) + " MPI worker ranks, " + std::to_string(threads) +
               " thread" + (threads > 1 ? "s" : "") + " per run";
  farm.run = [s = state_.get(), out = options.out, shared_fs = options.shared_fs, &log](
                 const Case& c, std::span<const SweepPoint> points, const OnFinished& done) {
    s->dispatch(c, points, out / c.name, shared_fs, done, log);
  };
  return farm;
}

void MpiFarm::serve(const std::vector<Case>& cases, const VerifyOptions& options) {
  State& s = *state_;
  std::cerr.rdbuf(s.real_cerr);
  s.real_cerr = nullptr;
  if (!options.shared_fs) {
    s.scratch = std::filesystem::temp_directory_path() /
                ("hydro-verify-rank" + std::to_string(s.rank) + "-" + std::to_string(::getpid()));
    std::filesystem::create_directories(s.scratch);
  }
  Worker worker(s.rank, cases, options, options.shared_fs ? options.out : s.scratch);
  try {
    send(0, ready);
    for (;;) {
      const Message m = wait_for(0, true);
      if (m.tag == stop) {
        s.stopped = true;
        return;
      }
      if (m.tag == file) worker.place(m.bytes);
      if (m.tag != point) continue;  // (an abandon of a point that had finished)
      const std::string r = worker.run(m.bytes);
      if (!r.empty()) send(0, result, r);
    }
  } catch (const Interrupted& e) {
    s.left = true;
    send(0, gone, e.what());
  } catch (const std::exception& e) {
    s.left = true;
    send(0, gone, e.what());
  }
}

#else  // a build without MPI: verify always runs alone

struct MpiFarm::State {};
MpiFarm::MpiFarm(std::unique_ptr<State> state) : state_(std::move(state)) {}
std::unique_ptr<MpiFarm> MpiFarm::join(int&, char**&) {
  return nullptr;
}
MpiFarm::~MpiFarm() = default;
int MpiFarm::rank() const {
  return 0;
}
int MpiFarm::ranks() const {
  return 1;
}
PointFarm MpiFarm::dispatcher(const VerifyOptions&, std::ostream&) {
  return {};
}
void MpiFarm::serve(const std::vector<Case>&, const VerifyOptions&) {}

#endif

}  // namespace hydro::verification
