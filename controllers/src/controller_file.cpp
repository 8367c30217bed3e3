#include "vsim/controllers/controller_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "vsim/controllers/blocks.hpp"
#include "vsim/controllers/plugin.hpp"
#include "vsim/core/linearise.hpp"
#include "vsim/files/expression.hpp"
#include "vsim/files/text.hpp"
#include "vsim/files/yaml_reader.hpp"
#include "vsim/lti/algebra.hpp"
#include "vsim/lti/realise.hpp"

namespace vsim::controllers {
namespace {

// How deeply blocks may nest in a controller file.
constexpr int kMaxBlockDepth = 256;
// A controller's states join the DAE, whose Newton matrix is dense in them: a run's cost grows
// with their cube (a 400th-order transfer function takes 0.65 s per simulated second, a 1999th
// 48 s). The shipped controllers have at most 20 (docs/reliability.md).
constexpr int kMaxControllerStates = 500;

const std::set<std::string> kBlockKinds = {"gain",     "tf",         "zpk",    "ss",
                                           "series",   "parallel",   "diag",   "stack",
                                           "feedback", "linearised", "plugin", "registered"};

// Places in controller files are described, not only keyed ("block 'K1' (tf) row 2"), so this
// reader writes the shared format with the description: FILE:LINE: WHERE: expected X, found Y.
class Reader : public files::YamlReader<ControllerError> {
 public:
  Reader(std::string file, std::filesystem::path base, ParameterLookup model,
         PlantLinearisation plant)
      : YamlReader(std::move(file)),
        base_(std::move(base)),
        model_(std::move(model)),
        plant_(std::move(plant)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& where,
                         const std::string& message) const {
    fail_at(n, where, message);
  }
  [[noreturn]] void expected(const YAML::Node& n, const std::string& where,
                             const std::string& what) const {
    expected_at(n, where, what);
  }
  void mapping(const YAML::Node& n, const std::string& where, const std::set<std::string>& allowed,
               const std::set<std::string>& required = {}) const {
    if (!n.IsMap()) expected(n, where, "a mapping");
    auto full = [&](const std::string& k) {
      return where.empty() ? "key '" + k + "'" : where + " key '" + k + "'";
    };
    unique_keys_at(n, full);
    for (const auto& kv : n)
      if (!allowed.count(kv.first.Scalar()))
        fail(kv.first, full(kv.first.Scalar()), "unknown key; expected one of: " + join_names(allowed));
    for (const auto& r : required)
      if (!n[r]) fail(n, where, "missing required key '" + r + "'");
  }

  std::optional<double> lookup(const std::string& name) const {
    if (auto it = params_.find(name); it != params_.end()) return it->second;
    if (model_) return model_(name);
    return std::nullopt;
  }
  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar() || n.Scalar().empty()) expected(n, key, "a number or \"${expression}\"");
    const std::string& s = n.Scalar();
    if (auto v = files::parse_number(s)) {
      if (!std::isfinite(*v)) expected(n, key, "a finite number");
      return *v;
    }
    auto look = [this](const std::string& name) { return lookup(name); };
    try {
      const std::string text = files::substitute_expressions(s, look);
      const double v = files::evaluate_expression(text, look);
      if (!std::isfinite(v)) fail(n, key, "the expression '" + s + "' is not finite");
      return v;
    } catch (const files::ExpressionError& e) {
      fail(n, key,
           std::string("cannot evaluate '") + s + "': " + e.what() +
               " (names are the controller's parameters and the model's)");
    }
  }
  std::string string(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar() || n.Scalar().empty()) expected(n, key, "a string");
    return n.Scalar();
  }
  std::vector<double> numbers(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() == 0) expected(n, key, "a non-empty list of numbers");
    std::vector<double> v;
    for (std::size_t i = 0; i < n.size(); ++i)
      v.push_back(number(n[i], key + "[" + std::to_string(i) + "]"));
    return v;
  }
  Eigen::MatrixXd matrix(const YAML::Node& n, const std::string& key, bool allow_empty) const {
    if (n.IsScalar()) return Eigen::MatrixXd::Constant(1, 1, number(n, key));
    if (!n.IsSequence()) expected(n, key, "a matrix (a list of rows)");
    if (n.size() == 0) {
      if (allow_empty) return Eigen::MatrixXd(0, 0);
      expected(n, key, "a non-empty matrix");
    }
    Eigen::MatrixXd m;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string rk = key + " row " + std::to_string(i + 1);
      const auto row = numbers(n[i], rk);
      if (i == 0)
        m.resize(static_cast<Eigen::Index>(n.size()), static_cast<Eigen::Index>(row.size()));
      if (static_cast<Eigen::Index>(row.size()) != m.cols())
        fail(n[i], rk,
             "has " + std::to_string(row.size()) + " entries, row 1 has " +
                 std::to_string(m.cols()));
      for (std::size_t j = 0; j < row.size(); ++j)
        m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = row[j];
    }
    return m;
  }

  void read_parameters(const YAML::Node& p) {
    if (!p.IsMap()) expected(p, "key 'parameters'", "a mapping of names to numbers or expressions");
    mapping(p, "parameters", [&] {
      std::set<std::string> s;
      for (const auto& kv : p) s.insert(kv.first.Scalar());
      return s;
    }());
    for (const auto& kv : p) {
      const std::string k = kv.first.Scalar();
      params_[k] = number(kv.second, "parameter '" + k + "'");
    }
  }

  void set_blocks(const YAML::Node& b) {
    if (!b.IsMap()) expected(b, "key 'blocks'", "a mapping of block names to blocks");
    std::map<std::string, int> seen;
    for (const auto& kv : b) {
      const std::string k = kv.first.Scalar();
      if (seen.count(k))
        fail(kv.first, "block '" + k + "'",
             "given twice (first on line " + std::to_string(seen[k]) + ")");
      seen[k] = kv.first.Mark().line + 1;
      if (kBlockKinds.count(k))
        fail(kv.first, "block '" + k + "'", "a block kind cannot be used as a block name");
      blocks_[k] = kv.second;
    }
  }

  std::shared_ptr<Controller> block(const YAML::Node& n, const std::string& where) {
    // Blocks nest (series of parallels of ...) and refer to each other by name: both are
    // bounded, so a hostile file is an error, not a stack overflow.
    struct Nest {
      int& depth;
      ~Nest() { --depth; }
    } nest{++depth_};
    if (depth_ > kMaxBlockDepth)
      fail(n, where,
           "blocks nested (or referring to each other by name) more than " +
               std::to_string(kMaxBlockDepth) + " levels deep");
    if (n.IsScalar()) {
      const std::string name = n.Scalar();
      if (auto it = built_.find(name); it != built_.end()) return it->second;
      const auto b = blocks_.find(name);
      if (b == blocks_.end()) {
        std::string list;
        for (const auto& [k, v] : blocks_) list += (list.empty() ? "" : ", ") + k;
        fail(n, where, "no block named '" + name + "'; blocks: " + (list.empty() ? "none" : list));
      }
      if (active_.count(name)) fail(n, where, "block '" + name + "' refers to itself (a cycle)");
      active_.insert(name);
      auto c = block(b->second, "block '" + name + "'");
      active_.erase(name);
      built_[name] = c;
      return c;
    }
    if (!n.IsMap() || n.size() != 1)
      expected(n, where,
               "a block: a block name or a mapping with one of gain, tf, zpk, ss, series, "
               "parallel, diag, stack, plugin, registered");
    mapping(n, where, kBlockKinds);
    const auto kv = *n.begin();
    const std::string kind = kv.first.Scalar();
    const YAML::Node v = kv.second;
    const std::string w = where + " (" + kind + ")";
    try {
      if (kind == "gain") return std::make_shared<LtiController>(gain(v, w));
      // The order of a block is bounded: see kMaxControllerStates.
      const auto bounded = [&](std::shared_ptr<Controller> c) {
        if (c->num_states() > kMaxControllerStates)
          fail(v, w,
               "has " + std::to_string(c->num_states()) + " states; a controller may have at most " +
                   std::to_string(kMaxControllerStates));
        return c;
      };
      if (kind == "tf")
        return bounded(std::make_shared<LtiController>(lti::realise(tf_matrix(v, w))));
      if (kind == "zpk") return bounded(std::make_shared<LtiController>(lti::realise(zpk(v, w))));
      if (kind == "ss") return bounded(std::make_shared<LtiController>(ss(v, w)));
      if (kind == "plugin") return plugin(v, w);
      if (kind == "registered") return registered(v, w);
      if (kind == "linearised") return linearised(v, w);
      if (kind == "feedback") {
        mapping(v, w, {"forward", "back"}, {"forward", "back"});
        const auto g = block(v["forward"], w + " forward"), h = block(v["back"], w + " back");
        if (!g->linear() || !h->linear())
          fail(v, w, "feedback needs linear (LTI) forward and back blocks");
        return bounded(
            std::make_shared<LtiController>(lti::feedback(*g->linear(), *h->linear())));
      }
      // compositions
      if (!v.IsSequence() || v.size() == 0) expected(v, w, "a non-empty list of blocks");
      std::vector<std::shared_ptr<Controller>> parts;
      std::vector<std::string> names;
      for (std::size_t i = 0; i < v.size(); ++i) {
        parts.push_back(block(v[i], w + " part " + std::to_string(i + 1)));
        names.push_back(v[i].IsScalar() ? v[i].Scalar() : kind + std::to_string(i + 1));
      }
      const Composition c = kind == "series"     ? Composition::Series
                            : kind == "parallel" ? Composition::Parallel
                            : kind == "diag"     ? Composition::Diag
                                                 : Composition::Stack;
      return bounded(compose(c, parts, names));
    } catch (const ControllerError& e) {
      const std::string msg = e.what();
      if (msg.rfind(file() + ":", 0) == 0) throw;
      fail(v, w, msg);
    } catch (const lti::Error& e) {
      fail(v, w, e.what());
    }
  }

  lti::StateSpace gain(const YAML::Node& v, const std::string& w) const {
    lti::StateSpace s;
    s.D = matrix(v, w, false);
    s.A.resize(0, 0);
    s.B.resize(0, s.D.cols());
    s.C.resize(s.D.rows(), 0);
    return s;
  }

  lti::TransferFunction tf_entry(const YAML::Node& e, const std::string& w) const {
    if (e.IsScalar()) return {{number(e, w)}, {1.0}};
    mapping(e, w, {"num", "den"}, {"num", "den"});
    lti::TransferFunction tf{numbers(e["num"], w + " num"), numbers(e["den"], w + " den")};
    return tf;
  }
  std::vector<std::vector<lti::TransferFunction>> tf_matrix(const YAML::Node& v,
                                                       const std::string& w) const {
    if (v.IsMap()) return {{tf_entry(v, w)}};  // a single SISO {num, den}
    if (!v.IsSequence() || v.size() == 0)
      expected(v, w, "a list of rows of transfer functions, or one {num, den}");
    std::vector<std::vector<lti::TransferFunction>> m;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string rk = w + " row " + std::to_string(i + 1);
      if (!v[i].IsSequence() || v[i].size() == 0)
        expected(v[i], rk, "a list of entries (numbers or {num, den})");
      if (i > 0 && v[i].size() != v[0].size())
        fail(v[i], rk,
             "has " + std::to_string(v[i].size()) + " entries, row 1 has " +
                 std::to_string(v[0].size()));
      std::vector<lti::TransferFunction> row;
      for (std::size_t j = 0; j < v[i].size(); ++j) {
        const std::string ek = rk + " entry " + std::to_string(j + 1);
        try {
          row.push_back(tf_entry(v[i][j], ek));
          lti::realise(row.back());  // proper and finite?
        } catch (const ControllerError& e) {
          const std::string msg = e.what();
          if (msg.rfind(file() + ":", 0) == 0) throw;
          fail(v[i][j], ek, msg);
        } catch (const lti::Error& e) {
          fail(v[i][j], ek, e.what());
        }
      }
      m.push_back(std::move(row));
    }
    return m;
  }

  std::vector<std::complex<double>> roots(const YAML::Node& n, const std::string& w) const {
    std::vector<std::complex<double>> r;
    if (!n) return r;
    if (!n.IsSequence()) expected(n, w, "a list of roots (numbers or [re, im] pairs)");
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string k = w + "[" + std::to_string(i) + "]";
      if (n[i].IsSequence()) {
        if (n[i].size() != 2) expected(n[i], k, "a complex root [re, im]");
        r.emplace_back(number(n[i][0], k), number(n[i][1], k));
      } else {
        r.emplace_back(number(n[i], k), 0.0);
      }
    }
    return r;
  }
  lti::TransferFunction zpk(const YAML::Node& v, const std::string& w) const {
    mapping(v, w, {"zeros", "poles", "gain"}, {"gain"});
    const auto z = roots(v["zeros"], w + " zeros"), p = roots(v["poles"], w + " poles");
    try {
      return lti::zpk_to_tf(z, p, number(v["gain"], w + " gain"));
    } catch (const lti::Error& e) {
      fail(v, w, e.what());
    }
  }

  lti::StateSpace ss(const YAML::Node& v, const std::string& w) const {
    mapping(v, w, {"A", "B", "C", "D"}, {"D"});
    lti::StateSpace s;
    s.D = matrix(v["D"], w + " D", false);
    const bool dyn = v["A"] || v["B"] || v["C"];
    if (dyn && !(v["A"] && v["B"] && v["C"]))
      fail(v, w, "A, B and C go together (give all three, or only D for a static gain)");
    if (!dyn) return gain(v["D"], w + " D");
    s.A = matrix(v["A"], w + " A", false);
    s.B = matrix(v["B"], w + " B", false);
    s.C = matrix(v["C"], w + " C", false);
    auto dims = [](const Eigen::MatrixXd& m) {
      return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
    };
    const Eigen::Index n = s.A.rows();
    if (s.A.cols() != n) fail(v["A"], w + " A", "must be square, is " + dims(s.A));
    if (s.B.rows() != n)
      fail(v["B"], w + " B", "must have " + std::to_string(n) + " rows (as A), is " + dims(s.B));
    if (s.C.cols() != n)
      fail(v["C"], w + " C", "must have " + std::to_string(n) + " columns (as A), is " + dims(s.C));
    if (s.D.rows() != s.C.rows() || s.D.cols() != s.B.cols())
      fail(v["D"], w + " D",
           "must be " + std::to_string(s.C.rows()) + "x" + std::to_string(s.B.cols()) +
               " (rows of C x columns of B), is " + dims(s.D));
    return s;
  }

  ControllerParameters block_parameters(const YAML::Node& p, const std::string& w) const {
    ControllerParameters out;
    if (!p) return out;
    if (!p.IsMap()) expected(p, w + " parameters", "a mapping of names to numbers");
    for (const auto& kv : p)
      out[kv.first.Scalar()] = number(kv.second, w + " parameter '" + kv.first.Scalar() + "'");
    return out;
  }
  std::shared_ptr<Controller> plugin(const YAML::Node& v, const std::string& w) const {
    mapping(v, w, {"library", "parameters", "rate"}, {"library"});
    const int line = v.Mark().line + 1;
    const std::string where = file() + ":" + std::to_string(line) + ": " + w;
    // A path is relative to the controller file; a bare file name is searched for
    // (VSIM_PLUGIN_PATH, the file's folder, vsim's plug-in folder; plugin.hpp).
    const std::filesystem::path lib =
        resolve_plugin_library(string(v["library"], w + " library"), base_, where);
    double rate = 0.0;
    if (v["rate"]) {
      rate = number(v["rate"], w + " rate");
      if (!(rate > 0)) expected(v["rate"], w + " rate", "a positive sample rate in Hz");
    }
    return load_plugin(lib, block_parameters(v["parameters"], w), rate, where);
  }
  std::shared_ptr<Controller> registered(const YAML::Node& v, const std::string& w) const {
    mapping(v, w, {"name", "parameters"}, {"name"});
    return ControllerRegistry::instance().create(string(v["name"], w + " name"),
                                                 block_parameters(v["parameters"], w));
  }

  std::shared_ptr<Controller> linearised(const YAML::Node& v, const std::string& w) const {
    mapping(v, w, {"inputs", "outputs"}, {"inputs", "outputs"});
    auto list = [&](const YAML::Node& n, const std::string& k) {
      if (!n.IsSequence() || n.size() == 0) expected(n, k, "a non-empty list of names");
      std::vector<std::string> out;
      for (std::size_t i = 0; i < n.size(); ++i) out.push_back(string(n[i], k));
      return out;
    };
    const auto ins = list(v["inputs"], w + " inputs"), outs = list(v["outputs"], w + " outputs");
    if (!plant_)
      fail(v, w,
           "a linearised block needs the model (read the file for a scenario or with "
           "vsim linearise MODEL --controller)");
    return std::make_shared<LtiController>(plant_(ins, outs));
  }


 private:
  std::filesystem::path base_;
  ParameterLookup model_;
  PlantLinearisation plant_;
  std::map<std::string, double> params_;
  std::map<std::string, YAML::Node> blocks_;
  std::map<std::string, std::shared_ptr<Controller>> built_;
  std::set<std::string> active_;
  int depth_ = 0;  ///< of block() calls
};

std::vector<std::string> names(const Reader& r, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() == 0) r.expected(n, key, "a non-empty list of signal names");
  std::vector<std::string> v;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < n.size(); ++i) {
    v.push_back(r.string(n[i], key + "[" + std::to_string(i) + "]"));
    if (!seen.insert(v.back()).second) r.fail(n[i], key, "'" + v.back() + "' is listed twice");
  }
  return v;
}

}  // namespace

ControllerSpec load_controller_from_string(const std::string& text, const std::string& display_name,
                                           const std::filesystem::path& base_dir,
                                           const ParameterLookup& model_parameters,
                                           const PlantLinearisation& plant) {
  const YAML::Node root = files::YamlReader<ControllerError>::load_text(text, display_name);
  Reader r(display_name, base_dir, model_parameters, plant);
  if (!root.IsMap())
    throw ControllerError(display_name + ":1: expected a mapping of controller keys");
  r.mapping(root, "",
            {"vsim_controller", "name", "description", "model", "parameters", "inputs", "outputs",
             "blocks", "controller"},
            {"vsim_controller", "name", "inputs", "outputs", "controller"});
  const double version = r.number(root["vsim_controller"], "key 'vsim_controller'");
  if (version != 1.0)
    r.fail(root["vsim_controller"], "key 'vsim_controller'",
           "format version " + root["vsim_controller"].Scalar() + " is not supported (expected 1)");
  ControllerSpec s;
  s.file = display_name;
  s.name = r.string(root["name"], "key 'name'");
  if (root["description"]) s.description = r.string(root["description"], "key 'description'");
  if (root["model"]) s.model = r.string(root["model"], "key 'model'");
  if (auto p = root["parameters"]) r.read_parameters(p);
  s.inputs = names(r, root["inputs"], "key 'inputs'");
  s.outputs = names(r, root["outputs"], "key 'outputs'");
  s.inputs_line = root["inputs"].Mark().line + 1;
  s.outputs_line = root["outputs"].Mark().line + 1;
  if (auto b = root["blocks"]) r.set_blocks(b);
  s.controller = r.block(root["controller"], "key 'controller'");
  const auto& c = *s.controller;
  if (c.num_inputs() != static_cast<int>(s.inputs.size()) ||
      c.num_outputs() != static_cast<int>(s.outputs.size()))
    r.fail(root["controller"], "key 'controller'",
           "the controller has " + std::to_string(c.num_inputs()) + " inputs and " +
               std::to_string(c.num_outputs()) + " outputs; the file lists " +
               std::to_string(s.inputs.size()) + " inputs and " +
               std::to_string(s.outputs.size()) + " outputs" +
               (dynamic_cast<const PluginController*>(&c)
                    ? " (plug-in '" +
                          dynamic_cast<const PluginController*>(&c)->plugin().library().string() +
                          "')"
                    : std::string()));
  return s;
}

std::shared_ptr<Controller> load_block_from_string(const std::string& text,
                                                   const std::string& display_name,
                                                   const std::filesystem::path& base_dir,
                                                   const ParameterLookup& model_parameters) {
  const YAML::Node root = files::YamlReader<ControllerError>::load_text(text, display_name);
  Reader r(display_name, base_dir, model_parameters, {});
  return r.block(root, "block");
}

std::string controller_model(const std::filesystem::path& file) {
  try {
    const YAML::Node root = YAML::Load(files::read_text_file(file, "controller file"));
    if (root.IsMap() && root["model"] && root["model"].IsScalar()) return root["model"].Scalar();
  } catch (const YAML::Exception&) {
  } catch (const files::FileError&) {  // load_controller says why
  }
  return "";
}

PlantLinearisation nominal_linearisation(const core::Model& model) {
  return [&model](const std::vector<std::string>& ins, const std::vector<std::string>& outs) {
    std::vector<int> in, out;
    for (const auto& n : ins) {
      const int i = model.find_input(n);
      if (i < 0)
        throw ControllerError("linearised: model '" + model.name + "' has no input '" + n + "'");
      in.push_back(i);
    }
    for (const auto& n : outs) {
      const int o = model.find_output(n);
      if (o < 0)
        throw ControllerError("linearised: model '" + model.name + "' has no output '" + n + "'");
      out.push_back(o);
    }
    const auto op = core::nominal_point(
        model, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.inputs.size())));
    return core::linearise(model, op, in, out);
  };
}

ControllerSpec load_controller(const std::filesystem::path& file,
                               const ParameterLookup& model_parameters,
                               const PlantLinearisation& plant) {
  std::string text;
  try {
    text = files::read_text_file(file, "controller file");
  } catch (const files::FileError& e) {
    throw ControllerError(e.what());
  }
  return load_controller_from_string(text, file.string(), file.parent_path(), model_parameters,
                                     plant);
}

}  // namespace vsim::controllers
