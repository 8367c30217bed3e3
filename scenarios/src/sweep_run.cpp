// Running a sweep: cases on worker threads in one process, results.csv and sweep.json.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "sweep_csv.hpp"
#include "vsim/analysis/linear_problem.hpp"
#include "vsim/analysis/ride_linear.hpp"
#include "vsim/files/atomic_file.hpp"
#include "vsim/lti/response.hpp"
#include "vsim/scenarios/scenario.hpp"
#include "vsim/scenarios/sweep.hpp"

namespace vsim::scenarios {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

/// Where a case's value of parameter i comes from, for the model's error messages.
std::string parameter_origin(const Sweep& s, std::size_t i) {
  return s.file.string() + ":" + std::to_string(s.parameters[i].line) + ": key 'parameters." +
         s.parameters[i].name + "'";
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every summary figure of a scenario run, from its summary.json (file order).
std::vector<std::pair<std::string, double>> scenario_metrics(const fs::path& summary) {
  const auto j = nlohmann::ordered_json::parse(read_text(summary));
  std::vector<std::pair<std::string, double>> m;
  for (const auto& [signal, figures] : j.at("signals").items())
    for (const char* f : {"min", "t_min", "max", "t_max", "peak_abs", "final", "rms"})
      m.emplace_back(signal + "." + f, figures.at(f).get<double>());
  m.emplace_back("max_position_constraint_violation",
                 j.at("max_position_constraint_violation").get<double>());
  m.emplace_back("max_velocity_constraint_violation",
                 j.at("max_velocity_constraint_violation").get<double>());
  m.emplace_back("solver.steps", j.at("solver").at("steps").get<double>());
  return m;
}

// D.c. gains and modes of the linearised case.
std::vector<std::pair<std::string, double>> linear_metrics(const Sweep& s, const SweepCase& c) {
  analysis::LinearProblemSpec spec;
  const auto& l = s.linearise;
  spec.model = l.model;
  spec.parameter_set = l.parameter_set;
  spec.at = l.at;
  spec.operating_inputs = l.operating_inputs;
  spec.inputs = l.inputs;
  spec.outputs = l.outputs;
  spec.inputs_key = s.file.string() + ": key 'linearise.inputs'";
  spec.outputs_key = s.file.string() + ": key 'linearise.outputs'";
  spec.controller =
      c.controller >= 0 ? s.controller_files[static_cast<std::size_t>(c.controller)] : l.controller;
  for (std::size_t i = 0; i < s.parameters.size(); ++i)
    spec.sets.push_back({s.parameters[i].name, format_value(c.values[i]), parameter_origin(s, i)});
  const auto problem = analysis::prepare_linear_problem(spec);
  const auto L = analysis::linearise(problem);
  std::vector<std::pair<std::string, double>> m;
  const Eigen::MatrixXd G = lti::dc_gain(L);
  for (int o = 0; o < L.num_outputs(); ++o)
    for (int i = 0; i < L.num_inputs(); ++i)
      m.emplace_back("dc_gain." + L.outputs[static_cast<std::size_t>(o)] + "." +
                         L.inputs[static_cast<std::size_t>(i)],
                     G(o, i));
  const auto modes = lti::modes(L);
  for (std::size_t k = 0; k < modes.size(); ++k) {
    const std::string p = "mode" + std::to_string(k + 1) + ".";
    m.emplace_back(p + "real", modes[k].eigenvalue.real());
    m.emplace_back(p + "imag", modes[k].eigenvalue.imag());
    m.emplace_back(p + "wn", modes[k].natural_frequency);
    m.emplace_back(p + "damping", modes[k].damping_ratio);
  }
  return m;
}

// The `vsim ride` figures of the case: OUTPUT.rms, and OUTPUT.rms_wk for accelerations.
std::vector<std::pair<std::string, double>> ride_metrics(const Sweep& s, const SweepCase& c) {
  const auto& rc = s.ride;
  analysis::LinearProblemSpec spec;
  spec.model = rc.model;
  spec.parameter_set = rc.parameter_set;
  spec.at = rc.at;
  spec.operating_inputs = rc.operating_inputs;
  spec.outputs = rc.outputs;
  spec.outputs_key = s.file.string() + ": key 'ride.outputs'";
  spec.controller = c.controller >= 0 ? s.controller_files[static_cast<std::size_t>(c.controller)]
                                      : rc.controller;
  for (std::size_t i = 0; i < s.parameters.size(); ++i)
    spec.sets.push_back({s.parameters[i].name, format_value(c.values[i]), parameter_origin(s, i)});
  scenarios::Iso8608 road = analysis::parse_iso8608_road(rc.road);
  road.n_min = rc.n_min;
  road.n_max = rc.n_max;
  const auto ride = analysis::ride_linear(spec, road, rc.speed);
  std::vector<std::pair<std::string, double>> m;
  for (const auto& f : ride.figures) {
    m.emplace_back(f.name + ".rms", f.rms);
    if (f.weighted) m.emplace_back(f.name + ".rms_wk", f.rms_wk);
  }
  return m;
}

// Keeps the requested metrics, in the order asked; a name the case does not give is an error.
std::vector<std::pair<std::string, double>> select(
    const std::vector<std::string>& wanted, std::vector<std::pair<std::string, double>> all) {
  if (wanted.empty()) return all;
  std::vector<std::pair<std::string, double>> out;
  for (const auto& w : wanted) {
    const auto it =
        std::find_if(all.begin(), all.end(), [&](const auto& m) { return m.first == w; });
    if (it == all.end()) {
      std::string names;
      for (const auto& m : all) names += (names.empty() ? "" : ", ") + m.first;
      throw std::runtime_error("metric '" + w +
                               "' is not a summary figure of this case; it has: " + names);
    }
    out.push_back(*it);
  }
  return out;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '"')
      q += "\"\"";
    else if (ch == '\n' || ch == '\r')
      q += ' ';
    else
      q += ch;
  }
  return q + "\"";
}

// One row of results.csv, as fields.
struct Row {
  int id = 0;
  std::vector<std::string> fields;  // every column, header order
};

// The messages of a distributed sweep. A rank asks for `want` cases (kWant, once), then sends
// each result (kResult), which also asks for one more; rank 0 answers every request with a
// case id (kCase) or kStop. A rank whose cases are done and whose every request was answered
// says kBye.
enum Tag : int { kWant = 1, kCase = 2, kStop = 3, kResult = 4, kBye = 5 };

void put_bytes(std::string& out, const void* p, std::size_t n) {
  out.append(static_cast<const char*>(p), n);
}
template <class T>
void put(std::string& out, T v) {
  put_bytes(out, &v, sizeof v);
}
void put_string(std::string& out, const std::string& v) {
  put<std::uint32_t>(out, static_cast<std::uint32_t>(v.size()));
  out += v;
}

class MessageReader {
 public:
  explicit MessageReader(const std::string& b) : b_(b) {}
  template <class T>
  T get() {
    T v;
    need(sizeof v);
    std::memcpy(&v, b_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string get_string() {
    const auto n = get<std::uint32_t>();
    need(n);
    std::string v = b_.substr(at_, n);
    at_ += n;
    return v;
  }

 private:
  void need(std::size_t n) const {
    if (at_ + n > b_.size()) throw std::runtime_error("sweep: a truncated message between ranks");
  }
  const std::string& b_;
  std::size_t at_ = 0;
};

std::string encode_int(int v) {
  std::string b;
  put<std::int32_t>(b, v);
  return b;
}
int decode_int(const std::string& b) {
  return MessageReader(b).get<std::int32_t>();
}

std::string case_dir_name(int id) {
  char name[32];
  std::snprintf(name, sizeof name, "case-%04d", id);
  return name;
}

// The messages of a rank other than 0: ask for `threads` cases, hand each case rank 0 sends to
// the threads, send each result back (asking for the next), until rank 0 has answered every
// request and no case is running.
void exchange(SweepTransport& t, SweepSummary& sum, const std::vector<SweepCase>& cases,
              std::mutex& mutex, std::condition_variable& cv, std::deque<const SweepCase*>& queue,
              std::deque<CaseResult>& results) {
  t.send(0, kWant, encode_int(sum.threads));
  long awaiting = sum.threads;  // requests rank 0 has not answered
  long running = 0;             // cases given to the threads, results not sent
  while (awaiting > 0 || running > 0) {
    if (awaiting > 0) {
      int from = 0, tag = 0;
      const std::string m = t.receive(from, tag);
      --awaiting;
      if (tag == kCase) {
        const int id = decode_int(m);
        if (id < 1 || id > sum.cases)
          throw std::runtime_error("sweep: rank 0 sent case " + std::to_string(id) +
                                   ", which this sweep does not have");
        {
          std::lock_guard<std::mutex> lock(mutex);
          queue.push_back(&cases[static_cast<std::size_t>(id - 1)]);
        }
        ++running;
        cv.notify_all();
      }
      continue;
    }
    CaseResult r;
    {
      std::unique_lock<std::mutex> lock(mutex);
      cv.wait(lock, [&] { return !results.empty(); });
      r = std::move(results.front());
      results.pop_front();
    }
    --running;
    ++sum.run;
    sum.failed += !r.ok;
    t.send(0, kResult, encode_case_result(r));
    ++awaiting;
  }
}

// A rank other than 0: runs the cases rank 0 gives it on `threads` threads; its calling thread
// does the messages.
SweepSummary serve_cases(const Sweep& s, const SweepRunOptions& opt) {
  const auto start = Clock::now();
  SweepTransport& t = *opt.transport;
  const auto cases = expand_cases(s);
  SweepSummary sum;
  sum.cases = static_cast<long>(cases.size());
  sum.ranks = t.size();
  sum.threads = opt.threads > 0
                    ? opt.threads
                    : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<const SweepCase*> queue;
  std::deque<CaseResult> results;
  bool stop = false;
  const auto worker = [&] {
    for (;;) {
      const SweepCase* c = nullptr;
      {
        std::unique_lock<std::mutex> lock(mutex);
        cv.wait(lock, [&] { return stop || !queue.empty(); });
        if (queue.empty()) return;
        c = queue.front();
        queue.pop_front();
      }
      CaseResult r = run_case(s, *c, opt.out_dir / "runs" / case_dir_name(c->id));
      {
        std::lock_guard<std::mutex> lock(mutex);
        results.push_back(std::move(r));
      }
      cv.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < sum.threads; ++k) pool.emplace_back(worker);
  const auto stop_threads = [&] {
    {
      std::lock_guard<std::mutex> lock(mutex);
      stop = true;
    }
    cv.notify_all();
    for (auto& th : pool) th.join();
  };
  try {
    exchange(t, sum, cases, mutex, cv, queue, results);
  } catch (...) {
    stop_threads();
    throw;
  }
  stop_threads();
  t.send(0, kBye, {});
  sum.wall_time = std::chrono::duration<double>(Clock::now() - start).count();
  return sum;
}

}  // namespace

std::string encode_case_result(const CaseResult& r) {
  std::string b;
  put<std::int32_t>(b, r.id);
  put<std::uint8_t>(b, r.ok ? 1 : 0);
  put<double>(b, r.wall_time);
  put_string(b, r.error);
  put<std::uint32_t>(b, static_cast<std::uint32_t>(r.metrics.size()));
  for (const auto& [name, v] : r.metrics) {
    put_string(b, name);
    put<double>(b, v);
  }
  return b;
}

CaseResult decode_case_result(const std::string& bytes) {
  MessageReader in(bytes);
  CaseResult r;
  r.id = in.get<std::int32_t>();
  r.ok = in.get<std::uint8_t>() != 0;
  r.wall_time = in.get<double>();
  r.error = in.get_string();
  const auto n = in.get<std::uint32_t>();
  for (std::uint32_t k = 0; k < n; ++k) {
    std::string name = in.get_string();
    r.metrics.emplace_back(std::move(name), in.get<double>());
  }
  return r;
}

CaseResult run_case(const Sweep& s, const SweepCase& c, const fs::path& run_dir) {
  CaseResult r;
  r.id = c.id;
  const auto start = Clock::now();
  try {
    if (s.kind == Sweep::CaseKind::Linearise) {
      r.metrics = select(s.metrics, linear_metrics(s, c));
    } else if (s.kind == Sweep::CaseKind::Ride) {
      r.metrics = select(s.metrics, ride_metrics(s, c));
    } else {
      Scenario sc = load_scenario(s.scenario);
      if (c.controller >= 0)
        sc.controller = s.controller_files[static_cast<std::size_t>(c.controller)];
      RunOptions ro;
      ro.out_dir = run_dir;
      ro.quiet = true;
      for (std::size_t i = 0; i < s.parameters.size(); ++i)
        ro.overrides.push_back(
            {s.parameters[i].name, format_value(c.values[i]), parameter_origin(s, i)});
      try {
        const auto result = run_scenario(sc, ro);
        r.metrics = select(s.metrics, scenario_metrics(result.summary));
      } catch (...) {
        if (!s.keep_runs) fs::remove_all(run_dir);
        throw;
      }
      if (!s.keep_runs) fs::remove_all(run_dir);
    }
    r.ok = true;
  } catch (const std::exception& e) {
    r.ok = false;
    r.error = e.what();
    r.metrics.clear();
  }
  r.wall_time = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

SweepSummary run_sweep(const Sweep& s, const SweepRunOptions& opt) {
  const auto start = Clock::now();
  // A scenario that cannot be read would fail every case: say so once, before any runs.
  if (s.kind == Sweep::CaseKind::Scenario) (void)load_scenario(s.scenario);
  SweepTransport* const transport =
      opt.transport && opt.transport->size() > 1 ? opt.transport : nullptr;
  if (transport && transport->rank() != 0) return serve_cases(s, opt);
  const auto cases = expand_cases(s);
  SweepSummary sum;
  sum.cases = static_cast<long>(cases.size());
  sum.ranks = transport ? transport->size() : 1;
  sum.threads = opt.threads > 0
                    ? opt.threads
                    : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  {
    std::error_code ec;
    if (fs::exists(opt.out_dir, ec) && !fs::is_directory(opt.out_dir, ec))
      throw std::runtime_error(opt.out_dir.string() +
                               ": the sweep's output directory exists and is not a directory");
    fs::create_directories(opt.out_dir, ec);
    if (ec)
      throw std::runtime_error(opt.out_dir.string() +
                               ": cannot create the sweep's output directory: " + ec.message());
  }
  sum.results = opt.out_dir / "results.csv";
  sum.sweep_json = opt.out_dir / "sweep.json";

  // The fixed columns: case, controller (with controllers:), each parameter, status, error.
  std::vector<std::string> fixed = {"case"};
  if (!s.controllers.empty()) fixed.push_back("controller");
  for (const auto& p : s.parameters) fixed.push_back(p.name);
  fixed.push_back("status");
  fixed.push_back("error");
  const auto case_fields = [&](const SweepCase& c) {
    std::vector<std::string> f = {std::to_string(c.id)};
    if (c.controller >= 0) f.push_back(s.controllers[static_cast<std::size_t>(c.controller)]);
    for (double v : c.values) f.push_back(format_value(v));
    return f;
  };

  std::vector<std::string> metric_names = s.metrics;  // empty: from the first case that runs
  std::map<int, Row> rows;                            // the cases done
  if (opt.resume && fs::exists(sum.results)) {
    std::ifstream in(sum.results);
    std::string line;
    std::vector<std::string> header;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (in.eof()) break;  // a last line without its newline was cut by a kill: redo that case
      const auto f = detail::csv_split(line);
      if (n == 1) {
        header = f;
        if (header.size() < fixed.size() || !std::equal(fixed.begin(), fixed.end(), header.begin()))
          throw SweepError(sum.results.string(), 1, "",
                           "the columns are not this sweep's; --resume continues the sweep "
                           "that wrote the file (remove it, or choose another --out)");
        metric_names.assign(header.begin() + static_cast<long>(fixed.size()), header.end());
        continue;
      }
      int id = 0;
      try {
        id = std::stoi(f.at(0));
      } catch (const std::exception&) {
        throw SweepError(sum.results.string(), n, "", "expected a case id, found \"" + f[0] + "\"");
      }
      if (id < 1 || id > sum.cases || f.size() != header.size())
        throw SweepError(sum.results.string(), n, "", "not a row of this sweep");
      const auto expected = case_fields(cases[static_cast<std::size_t>(id - 1)]);
      if (!std::equal(expected.begin(), expected.end(), f.begin()))
        throw SweepError(sum.results.string(), n, "",
                         "case " + std::to_string(id) +
                             " has other parameter values than this "
                             "sweep's; --resume continues the sweep that wrote the file");
      rows[id] = {id, f};
    }
  }
  sum.skipped = static_cast<long>(rows.size());
  std::vector<const SweepCase*> todo;
  for (const auto& c : cases)
    if (!rows.count(c.id)) todo.push_back(&c);

  // The journal: results.csv opened for appending; one whole line per write, flushed.
  std::mutex mutex;
  std::FILE* journal = nullptr;
  bool header_written = false;
  std::vector<Row> pending;  // rows before the columns are known (failures before a success)
  const auto row_line = [](const std::vector<std::string>& f) {
    std::string line;
    for (std::size_t i = 0; i < f.size(); ++i) line += (i ? "," : "") + csv_field(f[i]);
    return line + "\n";
  };
  const auto append = [&](const Row& row) {
    const std::string line = row_line(row.fields);
    if (std::fputs(line.c_str(), journal) < 0 || std::fflush(journal) != 0)
      throw files::FileError(sum.results.string() + ": cannot write");
  };
  if (opt.resume && !rows.empty()) {
    // Rewrite what was read (dropping a cut last line) before appending.
    std::vector<std::string> header = fixed;
    header.insert(header.end(), metric_names.begin(), metric_names.end());
    std::string text = row_line(header);
    for (const auto& [id, row] : rows) text += row_line(row.fields);
    files::AtomicFile::write(sum.results, text);
    journal = std::fopen(sum.results.c_str(), "a");
    header_written = true;
  } else {
    journal = std::fopen(sum.results.c_str(), "w");
  }
  if (!journal) throw files::FileError(sum.results.string() + ": cannot open for writing");
  const auto finish_row = [&](const SweepCase& c, const CaseResult& r) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!header_written && (r.ok || !s.metrics.empty())) {
      if (metric_names.empty())
        for (const auto& m : r.metrics) metric_names.push_back(m.first);
      std::vector<std::string> header = fixed;
      header.insert(header.end(), metric_names.begin(), metric_names.end());
      const std::string line = row_line(header);
      std::fputs(line.c_str(), journal);
      header_written = true;
    }
    Row row{c.id, case_fields(c)};
    row.fields.push_back(r.ok ? "ok" : "failed");
    row.fields.push_back(r.error);
    const auto nfixed = row.fields.size();
    for (const auto& name : metric_names) {
      const auto it = std::find_if(r.metrics.begin(), r.metrics.end(),
                                   [&](const auto& m) { return m.first == name; });
      row.fields.push_back(it == r.metrics.end() ? "" : format_value(it->second));
    }
    if (!header_written) {
      pending.push_back(row);
    } else {
      for (auto& p : pending) {
        p.fields.resize(nfixed + metric_names.size());
        append(p);
        rows[p.id] = p;
      }
      pending.clear();
      append(row);
    }
    rows[c.id] = row;
  };

  std::atomic<std::size_t> next{0};
  std::atomic<long> done{0}, failed{0};
  std::vector<double> case_wall(cases.size(), 0.0);
  std::exception_ptr fatal;
  // After a case, on whichever thread ran it or received its result: its row, its time, the
  // progress. False when the row cannot be written (the sweep stops).
  const auto complete = [&](const SweepCase& c, const CaseResult& r) {
    try {
      finish_row(c, r);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!fatal) fatal = std::current_exception();
      next = todo.size();
      return false;
    }
    case_wall[static_cast<std::size_t>(c.id - 1)] = r.wall_time;
    if (!r.ok) ++failed;
    const long d = ++done;
    if (opt.progress) {
      std::lock_guard<std::mutex> lock(mutex);
      opt.progress(d, static_cast<long>(todo.size()), failed.load());
    }
    return true;
  };
  const auto worker = [&] {
    for (;;) {
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      const SweepCase& c = *todo[k];
      if (!complete(c, run_case(s, c, opt.out_dir / "runs" / case_dir_name(c.id)))) return;
    }
  };
  std::vector<std::thread> pool;
  const int nthreads = std::min<int>(sum.threads, std::max<int>(1, static_cast<int>(todo.size())));
  for (int t = 0; t < nthreads; ++t) pool.emplace_back(worker);
  if (transport) {
    // Rank 0's calling thread serves the other ranks from the same counter as its own threads:
    // a rank gets its next case only when it has sent the last one's result.
    const auto answer = [&](int to) {
      const std::size_t k = next.fetch_add(1);
      if (k < todo.size())
        transport->send(to, kCase, encode_int(todo[k]->id));
      else
        transport->send(to, kStop, {});
    };
    const auto serve_ranks = [&](const auto& reply) {
      for (int byes = 0; byes < transport->size() - 1;) {
        int from = 0, tag = 0;
        const std::string m = transport->receive(from, tag);
        if (tag == kWant) {
          for (int n = decode_int(m); n > 0; --n) reply(from);
        } else if (tag == kResult) {
          const CaseResult r = decode_case_result(m);
          if (r.id < 1 || r.id > sum.cases)
            throw std::runtime_error("sweep: rank " + std::to_string(from) + " sent case " +
                                     std::to_string(r.id) + ", which this sweep does not have");
          complete(cases[static_cast<std::size_t>(r.id - 1)], r);
          reply(from);
        } else if (tag == kBye) {
          ++byes;
        }
      }
    };
    try {
      serve_ranks(answer);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!fatal) fatal = std::current_exception();
      next = todo.size();
    }
  }
  for (auto& t : pool) t.join();
  std::fclose(journal);
  if (fatal) std::rethrow_exception(fatal);

  // Every case failed and no metrics were asked for: the columns are the fixed ones.
  std::vector<std::string> header = fixed;
  header.insert(header.end(), metric_names.begin(), metric_names.end());
  std::string text = row_line(header);
  for (auto& p : pending) rows[p.id] = p;
  long failures = 0;
  for (auto& [id, row] : rows) {
    row.fields.resize(header.size());
    failures += row.fields[fixed.size() - 2] != "ok";
    text += row_line(row.fields);
  }
  files::AtomicFile::write(sum.results, text);  // in case order, whatever the threads did

  sum.run = static_cast<long>(todo.size());
  sum.failed = failures;
  sum.wall_time = std::chrono::duration<double>(Clock::now() - start).count();

  nlohmann::ordered_json j;
  j["sweep_file"] = s.file.string();
  j["name"] = s.name;
  j["description"] = s.description;
  const char* kinds[] = {"scenario", "linearise", "ride"};
  j["kind"] = kinds[static_cast<int>(s.kind)];
  if (s.kind == Sweep::CaseKind::Scenario) {
    j["scenario"] = s.scenario.string();
  } else if (s.kind == Sweep::CaseKind::Linearise) {
    j["model"] = s.linearise.model;
  } else {
    j["model"] = s.ride.model;
    j["road"] = s.ride.road;
    j["speed"] = s.ride.speed;
  }
  const char* combine[] = {"grid", "zip", "random", "latin_hypercube"};
  j["combine"] = combine[static_cast<int>(s.combine)];
  if (s.combine == Sweep::Combine::Random || s.combine == Sweep::Combine::LatinHypercube) {
    j["samples"] = s.samples;
    j["seed"] = s.seed;
    j["rng"] = "xoshiro256** seeded by SplitMix64";
  }
  j["controllers"] = s.controllers;
  nlohmann::ordered_json params = nlohmann::json::array();
  for (const auto& p : s.parameters) params.push_back(p.name);
  j["parameters"] = params;
  j["metrics"] = metric_names;
  nlohmann::ordered_json list = nlohmann::json::array();
  for (const auto& c : cases) {
    nlohmann::ordered_json e;
    e["case"] = c.id;
    if (c.controller >= 0) e["controller"] = s.controllers[static_cast<std::size_t>(c.controller)];
    for (std::size_t i = 0; i < c.values.size(); ++i) e[s.parameters[i].name] = c.values[i];
    list.push_back(e);
  }
  j["cases"] = list;
  j["cases_total"] = sum.cases;
  j["cases_run"] = sum.run;
  j["cases_skipped"] = sum.skipped;
  j["failures"] = sum.failed;
  j["threads"] = nthreads;
  j["mpi_ranks"] = sum.ranks;
  j["wall_time_s"] = sum.wall_time;
  double total = 0.0, worst = 0.0;
  for (double w : case_wall) total += w, worst = std::max(worst, w);
  j["case_wall_time_s"] = {{"sum", total},
                           {"mean", sum.run ? total / static_cast<double>(sum.run) : 0.0},
                           {"max", worst}};
  files::AtomicFile::write(sum.sweep_json, j.dump(2) + "\n");
  sum.plots = write_sweep_plots(s, opt.out_dir);
  return sum;
}

}  // namespace vsim::scenarios
