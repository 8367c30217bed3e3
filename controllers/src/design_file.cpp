#include "vsim/controllers/design_file.hpp"

#include <yaml-cpp/yaml.h>

#include <complex>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace vsim::controllers {

namespace {

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string matrix(const Eigen::MatrixXd& M) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    s += i ? ", [" : "[";
    for (Eigen::Index j = 0; j < M.cols(); ++j) s += (j ? ", " : "") + num(M(i, j));
    s += "]";
  }
  return s + "]";
}

struct Reader {
  std::string file;
  std::map<std::string, YAML::Node> named;
  std::map<std::string, LtiSystem> done;
  std::set<std::string> active;

  [[noreturn]] void fail(const YAML::Node& n, const std::string& what) const {
    throw std::runtime_error(file + ":" + std::to_string(n.Mark().line + 1) + ": " + what);
  }

  double number(const YAML::Node& n, const std::string& where) const {
    if (!n.IsScalar()) fail(n, where + ": expected a number");
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, where + ": expected a number, found '" + n.Scalar() +
                  "' (expressions need the controller runtime's reader)");
    }
  }

  std::vector<double> numbers(const YAML::Node& n, const std::string& where) const {
    if (!n.IsSequence()) fail(n, where + ": expected a list of numbers");
    std::vector<double> v;
    for (const auto& x : n) v.push_back(number(x, where));
    return v;
  }

  Eigen::MatrixXd mat(const YAML::Node& n, const std::string& where, Eigen::Index rows_hint) const {
    if (!n || !n.IsSequence()) fail(n ? n : YAML::Node(), where + ": expected a list of rows");
    if (n.size() == 0) return Eigen::MatrixXd(rows_hint < 0 ? 0 : rows_hint, 0);
    std::vector<std::vector<double>> rows;
    for (const auto& r : n) rows.push_back(numbers(r, where));
    Eigen::MatrixXd M(static_cast<Eigen::Index>(rows.size()),
                      static_cast<Eigen::Index>(rows[0].size()));
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].size() != rows[0].size())
        fail(n, where + ": row " + std::to_string(i + 1) + " has " +
                    std::to_string(rows[i].size()) + " entries, expected " +
                    std::to_string(rows[0].size()));
      for (std::size_t j = 0; j < rows[i].size(); ++j)
        M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
    }
    return M;
  }

  std::complex<double> root(const YAML::Node& n, const std::string& where) const {
    if (n.IsSequence()) {
      if (n.size() != 2) fail(n, where + ": a complex root is [re, im]");
      return {number(n[0], where), number(n[1], where)};
    }
    return number(n, where);
  }

  LtiSystem siso(const YAML::Node& e, const std::string& where) const {
    if (e.IsScalar()) return static_gain(Eigen::MatrixXd::Constant(1, 1, number(e, where)));
    if (!e.IsMap() || !e["num"] || !e["den"])
      fail(e, where + ": expected a number or {num: [...], den: [...]}");
    try {
      return transfer_function(numbers(e["num"], where + " num"),
                               numbers(e["den"], where + " den"));
    } catch (const std::invalid_argument& x) {
      fail(e, where + ": " + x.what());
    }
  }

  LtiSystem block(const YAML::Node& n, const std::string& where) {
    if (n.IsScalar()) {
      const std::string name = n.Scalar();
      if (done.count(name)) return done.at(name);
      if (!named.count(name)) fail(n, where + ": unknown block '" + name + "'");
      if (active.count(name)) fail(n, where + ": block '" + name + "' refers to itself");
      active.insert(name);
      LtiSystem g = block(named.at(name), "block '" + name + "'");
      active.erase(name);
      return done[name] = g;
    }
    if (!n.IsMap() || n.size() != 1)
      fail(
          n,
          where +
              ": expected a block name or one of gain, tf, zpk, ss, series, parallel, diag, stack");
    const std::string kind = n.begin()->first.Scalar();
    const YAML::Node v = n.begin()->second;
    const std::string w = where + " (" + kind + ")";
    try {
      if (kind == "gain") {
        if (v.IsScalar()) return static_gain(Eigen::MatrixXd::Constant(1, 1, number(v, w)));
        return static_gain(mat(v, w, -1));
      }
      if (kind == "tf") {
        if (!v.IsSequence() || v.size() == 0) fail(v, w + ": expected a list of rows of entries");
        std::vector<std::vector<LtiSystem>> rows;
        for (const auto& r : v) {
          if (!r.IsSequence()) fail(r, w + ": expected a row (list) of entries");
          rows.emplace_back();
          for (const auto& e : r) rows.back().push_back(siso(e, w));
        }
        return transfer_matrix(rows);
      }
      if (kind == "zpk") {
        if (!v.IsMap() || !v["gain"])
          fail(v, w + ": expected {zeros: [...], poles: [...], gain: k}");
        Eigen::VectorXcd z(v["zeros"] ? static_cast<Eigen::Index>(v["zeros"].size()) : 0);
        Eigen::VectorXcd p(v["poles"] ? static_cast<Eigen::Index>(v["poles"].size()) : 0);
        for (Eigen::Index i = 0; i < z.size(); ++i)
          z[i] = root(v["zeros"][static_cast<std::size_t>(i)], w);
        for (Eigen::Index i = 0; i < p.size(); ++i)
          p[i] = root(v["poles"][static_cast<std::size_t>(i)], w);
        std::vector<double> nn = poly_from_roots(z);
        for (double& c : nn) c *= number(v["gain"], w);
        return transfer_function(nn, poly_from_roots(p));
      }
      if (kind == "ss") {
        if (!v.IsMap() || !v["A"] || !v["B"] || !v["C"] || !v["D"])
          fail(v, w + ": expected {A: ..., B: ..., C: ..., D: ...}");
        LtiSystem g{mat(v["A"], w + " A", 0), Eigen::MatrixXd(), Eigen::MatrixXd(),
                    mat(v["D"], w + " D", -1)};
        g.B = mat(v["B"], w + " B", g.A.rows());
        g.C = mat(v["C"], w + " C", g.D.rows());
        if (g.B.size() == 0) g.B = Eigen::MatrixXd(g.A.rows(), g.D.cols());
        if (g.C.size() == 0) g.C = Eigen::MatrixXd(g.D.rows(), g.A.rows());
        g.check();
        return g;
      }
      if (kind == "series" || kind == "parallel" || kind == "diag" || kind == "stack") {
        if (!v.IsSequence() || v.size() == 0) fail(v, w + ": expected a list of blocks");
        LtiSystem g = block(v[0], w + " part 1");
        for (std::size_t i = 1; i < v.size(); ++i) {
          const LtiSystem b = block(v[i], w + " part " + std::to_string(i + 1));
          g = kind == "series"     ? series(g, b)
              : kind == "parallel" ? parallel(g, b)
              : kind == "diag"     ? block_diagonal(g, b)
                                   : stack_outputs(g, b);
        }
        return g;
      }
    } catch (const std::invalid_argument& x) {
      fail(n, w + ": " + x.what());
    }
    if (kind == "plugin")
      fail(n, where + ": a plug-in block has no linear model for the design tools");
    fail(n, where + ": unknown block kind '" + kind +
                "'; expected gain, tf, zpk, ss, series, parallel, diag, stack");
  }
};

std::vector<std::string> names(const Reader& r, const YAML::Node& n, const std::string& key) {
  if (!n || !n.IsSequence())
    r.fail(n ? n : YAML::Node(), "key '" + key + "': expected a list of names");
  std::vector<std::string> v;
  for (const auto& x : n) v.push_back(x.Scalar());
  return v;
}

}  // namespace

std::string format_design_file(const DesignFile& f) {
  std::ostringstream o;
  for (const auto& c : f.comments) o << "# " << c << "\n";
  o << "vsim_controller: 1\n";
  o << "name: " << f.name << "\n";
  if (!f.description.empty()) o << "description: \"" << f.description << "\"\n";
  if (!f.model.empty()) o << "model: " << f.model << "\n";
  auto list = [](const std::vector<std::string>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
    return s + "]";
  };
  o << "inputs: " << list(f.inputs) << "\n";
  o << "outputs: " << list(f.outputs) << "\n";
  o << "blocks:\n";
  for (const auto& [name, g] : f.blocks) {
    o << "  " << name << ":\n";
    if (g.order() == 0) {
      o << "    gain: " << matrix(g.D) << "\n";
    } else {
      o << "    ss:\n";
      o << "      A: " << matrix(g.A) << "\n";
      o << "      B: " << matrix(g.B) << "\n";
      o << "      C: " << matrix(g.C) << "\n";
      o << "      D: " << matrix(g.D) << "\n";
    }
  }
  o << "controller: " << f.controller << "\n";
  return o.str();
}

LoadedDesign read_design_file(const std::filesystem::path& path) {
  Reader r;
  r.file = path.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(r.file);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(r.file + ": cannot open the controller file");
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(r.file + ":" + std::to_string(e.mark.line + 1) +
                             ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap())
    throw std::runtime_error(r.file + ":1: expected a mapping (a controller file)");
  if (!root["vsim_controller"])
    throw std::runtime_error(r.file + ":1: missing key 'vsim_controller' (format version)");
  if (!root["controller"]) throw std::runtime_error(r.file + ":1: missing key 'controller'");
  LoadedDesign d;
  d.name = root["name"] ? root["name"].Scalar() : path.stem().string();
  d.model = root["model"] ? root["model"].Scalar() : "";
  d.inputs = names(r, root["inputs"], "inputs");
  d.outputs = names(r, root["outputs"], "outputs");
  if (root["parameters"])
    r.fail(root["parameters"], "key 'parameters': the design tools read numeric files only");
  if (const YAML::Node b = root["blocks"]) {
    if (!b.IsMap()) r.fail(b, "key 'blocks': expected a mapping of names to blocks");
    for (const auto& kv : b) r.named[kv.first.Scalar()] = kv.second;
  }
  d.system = r.block(root["controller"], "controller");
  if (d.system.inputs() != static_cast<int>(d.inputs.size()) ||
      d.system.outputs() != static_cast<int>(d.outputs.size()))
    r.fail(root["controller"], "controller: the block has " + std::to_string(d.system.inputs()) +
                                   " inputs and " + std::to_string(d.system.outputs()) +
                                   " outputs; 'inputs' lists " + std::to_string(d.inputs.size()) +
                                   " and 'outputs' " + std::to_string(d.outputs.size()));
  return d;
}

LtiSystem parse_block_text(const std::string& yaml, const std::string& what) {
  Reader r;
  r.file = what;
  YAML::Node n;
  try {
    n = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(what + ": malformed YAML: " + e.msg);
  }
  return r.block(n, "block");
}

}  // namespace vsim::controllers
