#include "core/fsm/fsm_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <initializer_list>
#include <optional>
#include <utility>

#include "core/fsm/fsm_validator.h"
#include "core/util/message_text.h"
#include "core/util/number_format.h"

namespace automode {

namespace {

constexpr std::string_view kTargetHint = "absolute target index? see named dialect / legacy mode";
constexpr size_t kNone = static_cast<size_t>(-1);

// a flag split into its stem and indices: "--n1x2" → {"n", 1, 2}; -1 marks an absent index
struct Flag {
  std::string_view stem;
  int i = -1;
  int j = -1;
};

bool looks_like_flag(std::string_view t) { return t.size() >= 2 && t[0] == '-' && t[1] == '-'; }

// reads a canonical decimal index (no sign, no leading zero) at t[p...]
bool read_index(std::string_view t, size_t& p, int& out) {
  const size_t begin = p;
  while (p < t.size() && std::isdigit(static_cast<unsigned char>(t[p]))) ++p;
  const size_t len = p - begin;
  if (len == 0 || len > 6 || (len > 1 && t[begin] == '0')) return false;
  std::from_chars(t.data() + begin, t.data() + p, out);
  return true;
}

std::optional<Flag> parse_flag(std::string_view t) {
  if (!looks_like_flag(t)) return std::nullopt;
  size_t p = 2;
  while (p < t.size() && std::islower(static_cast<unsigned char>(t[p]))) ++p;
  Flag f;
  f.stem = t.substr(2, p - 2);
  if (f.stem.empty()) return std::nullopt;
  if (p == t.size()) return f;
  if (!read_index(t, p, f.i)) return std::nullopt;
  if (p == t.size()) return f;
  if (t[p] != 'x') return std::nullopt;
  ++p;
  if (!read_index(t, p, f.j) || p != t.size()) return std::nullopt;
  return f;
}

bool is_one_of(std::string_view s, std::span<const std::string_view> list) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

// a parameter flag stem as written in the string and the numeric key it is stored under
struct ParamFlag {
  std::string_view stem;
  std::string_view key;
};

class Reader {
 public:
  Reader(std::span<const std::string> tokens, const FsmReadOptions& options)
      : toks_(tokens), opt_(options), used_(tokens.size(), false), state_of_(tokens.size(), -1),
        edge_of_(tokens.size(), -1) {}

  Expected<FsmReadResult> run() {
    if (toks_.empty()) return Error{"empty FSM string: expected '--nstates K' followed by '--s0 BEH' ..."};
    dialect_ = detect_dialect();
    if (auto e = read_nstates()) return *e;
    if (auto e = locate_states()) return *e;
    Pfsm fsm;
    fsm.states.resize(k_);
    for (int i = 0; i < k_; ++i)
      if (auto e = read_state(i, fsm.states[i])) return *e;
    if (auto e = report_unused()) return *e;
    return FsmReadResult{std::move(fsm), std::move(warnings_), dialect_};
  }

 private:
  using Failure = std::optional<Error>;

  bool named() const { return dialect_ == FsmDialect::Named; }
  size_t size() const { return toks_.size(); }

  static std::string pos(size_t idx) { return std::to_string(idx + 1); }
  std::string tok(size_t idx) const { return "token " + pos(idx) + " '" + message_excerpt(toks_[idx]) + "'"; }

  // the value after the flag at idx, consumed; nullopt at the end of the input
  std::optional<std::string_view> take_value(size_t idx) {
    if (idx + 1 >= size()) return std::nullopt;
    used_[idx + 1] = true;
    return std::string_view(toks_[idx + 1]);
  }
  static std::string got(const std::optional<std::string_view>& v) {
    return v ? "'" + message_excerpt(*v) + "'" : std::string("end of input");
  }

  std::vector<size_t> find_all(size_t begin, size_t end, std::string_view text) const {
    std::vector<size_t> hits;
    for (size_t idx = begin; idx < end; ++idx)
      if (toks_[idx] == text) hits.push_back(idx);
    return hits;
  }

  // position of the exact token text in [begin, end); a repeat inside the slice is an error
  Expected<size_t> find_unique(size_t begin, size_t end, const std::string& text, const std::string& slice) const {
    auto hits = find_all(begin, end, text);
    if (hits.size() > 1)
      return Error{tok(hits[1]) + ": duplicate in the slice of " + slice + " (first at token " + pos(hits[0]) + ")"};
    return hits.empty() ? kNone : hits[0];
  }

  FsmDialect detect_dialect() const {
    if (opt_.dialect != FsmDialect::Auto) return opt_.dialect;
    for (size_t idx = 0; idx + 1 < size(); ++idx) {
      auto f = parse_flag(toks_[idx]);
      if (f && f->stem == "s" && f->i >= 0 && f->j < 0 && find_behaviour_by_name(toks_[idx + 1]))
        return FsmDialect::Named;
    }
    return FsmDialect::Numeric;
  }

  Failure read_nstates() {
    auto hits = find_all(0, size(), "--nstates");
    const std::string expected = "expected the number of states 1.." + std::to_string(opt_.max_states);
    if (hits.empty()) return Error{"missing '--nstates K': " + expected};
    if (hits.size() > 1) return Error{tok(hits[1]) + ": repeated (first '--nstates' at token " + pos(hits[0]) + ")"};
    nstates_at_ = hits[0];
    used_[nstates_at_] = true;
    auto v = take_value(nstates_at_);
    auto k = v ? parse_integral(*v) : std::nullopt;
    if (!k) return Error{tok(nstates_at_) + ": " + expected + " (an integer), got " + got(v)};
    if (*k < 1 || *k > opt_.max_states) return Error{tok(nstates_at_) + ": " + expected + ", got " + got(v)};
    k_ = static_cast<int>(*k);
    return std::nullopt;
  }

  // finds every --si, checks presence, uniqueness and order, and marks the state slices
  Failure locate_states() {
    state_pos_.assign(k_, kNone);
    const std::string range = "--s0..--s" + std::to_string(k_ - 1);
    for (size_t idx = 0; idx < size(); ++idx) {
      auto f = parse_flag(toks_[idx]);
      if (!f || f->stem != "s" || f->i < 0 || f->j >= 0) continue;
      if (f->i >= k_)
        return Error{tok(idx) + ": state index " + std::to_string(f->i) + " out of range, '--nstates " +
                     std::to_string(k_) + "' (token " + pos(nstates_at_) + ") allows " + range};
      if (state_pos_[f->i] != kNone)
        return Error{tok(idx) + ": repeated (first '" + message_excerpt(toks_[idx]) + "' at token " + pos(state_pos_[f->i]) + ")"};
      state_pos_[f->i] = idx;
    }
    for (int i = 0; i < k_; ++i)
      if (state_pos_[i] == kNone)
        return Error{tok(nstates_at_) + ": " + std::to_string(k_) + " states announced, expected " + range +
                     ", but '--s" + std::to_string(i) + "' is missing"};
    for (int i = 1; i < k_; ++i)
      if (state_pos_[i] < state_pos_[i - 1])
        return Error{tok(state_pos_[i]) + ": states out of order, it stands before '--s" + std::to_string(i - 1) +
                     "' (token " + pos(state_pos_[i - 1]) + ")"};
    edge_count_.assign(k_, 0);
    for (int i = 0; i < k_; ++i)
      for (size_t idx = state_pos_[i]; idx < state_end(i); ++idx) state_of_[idx] = i;
    return std::nullopt;
  }

  size_t state_end(int i) const { return i + 1 < k_ ? state_pos_[i + 1] : size(); }

  // BEH or COND after the flag at idx: an id, or in the named dialect also a module name
  Expected<const ModuleSpec*> read_module(size_t at, ModuleKind kind) {
    const bool behaviour = kind == ModuleKind::Behaviour;
    const std::string ids = "id 0.." + std::to_string(kModuleCount - 1);
    const std::string expected = std::string("expected a ") + (behaviour ? "behaviour " : "condition ") +
                                 (named() ? "name or " : "") + ids;
    auto v = take_value(at);
    if (!v) return Error{tok(at) + ": " + expected + ", got end of input"};
    if (const ModuleSpec* m = behaviour ? find_behaviour_by_name(*v) : find_condition_by_name(*v)) {
      if (named()) return m;
      return Error{tok(at) + ": " + expected + ", got " + got(v) +
                   "; module names belong to the named dialect (chosen when a '--sN' value is a behaviour name)"};
    }
    auto id = parse_integral(*v);
    const ModuleSpec* m = nullptr;
    if (id && *id >= 0 && *id < kModuleCount) m = behaviour ? find_behaviour(int(*id)) : find_condition(int(*id));
    if (!m) return Error{tok(at) + ": " + expected + ", got " + got(v)};
    return m;
  }

  // the flags a module's slice may hold, from the registry: every numeric flag of the kind, and in
  // the named dialect every paper stem, the module's own meaning first (α is att for attraction,
  // rep for repulsion: §5.4)
  std::vector<ParamFlag> param_flags(std::span<const ModuleSpec> kind, const ModuleSpec* module) const {
    std::vector<ParamFlag> flags;
    auto add = [&](std::string_view stem, std::string_view key) {
      for (const ParamFlag& f : flags)
        if (f.stem == stem) return;
      flags.push_back({stem, key});
    };
    for (const ModuleSpec& m : kind)
      for (const ParameterSpec& p : m.params) add(p.flag, p.flag);
    if (named()) {
      if (module)
        for (const ParameterSpec& p : module->params) add(p.named_flag, p.flag);
      for (const ModuleSpec& m : kind)
        for (const ParameterSpec& p : m.params) add(p.named_flag, p.flag);
    }
    return flags;
  }

  // the parameters of one module inside [begin, end), stored in string order under numeric keys
  Failure read_params(size_t owner_at, size_t begin, size_t end, const std::string& suffix, const std::string& owner,
                      const ModuleSpec& module, const std::vector<ParamFlag>& flags, ModuleParams& params) {
    struct Hit {
      size_t at;
      const ParamFlag* flag;
    };
    std::vector<Hit> hits;
    for (const auto& flag : flags)
      for (size_t at : find_all(begin, end, "--" + std::string(flag.stem) + suffix)) hits.push_back({at, &flag});
    std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.at < b.at; });

    // a key is set once per slice, whichever synonym spells it
    for (size_t a = 0; a < hits.size(); ++a)
      for (size_t b = 0; b < a; ++b)
        if (hits[b].flag->key == hits[a].flag->key)
          return Error{tok(hits[a].at) + ": duplicate in the slice of " + owner + ", " + std::string(hits[a].flag->key) +
                       " already set by " + tok(hits[b].at)};

    const std::string label(module.label);
    for (const Hit& hit : hits) {
      const std::string key(hit.flag->key);
      used_[hit.at] = true;
      auto v = take_value(hit.at);
      auto value = v ? parse_real(*v) : std::nullopt;
      if (!value) return Error{tok(hit.at) + ": expected a real value for " + key + ", got " + got(v)};
      const ParameterSpec* spec = module.param(key);
      if (!spec) {
        warnings_.push_back(tok(hit.at) + ": " + key + " is not a parameter of " + label + " (" + owner +
                            "); kept, AutoMoDe ignores it");
        params.set(key, *value);
        continue;
      }
      const std::string named_as = "(" + std::string(spec->symbol) + ")";
      if (hit.flag->stem != hit.flag->key && hit.flag->stem != spec->named_flag)
        warnings_.push_back(tok(hit.at) + ": " + label + " calls its " + key + " '" + std::string(spec->named_flag) +
                            "', not '" + std::string(hit.flag->stem) + "'; read as " + key);
      // AutoMoDe keeps rwm, att, rep and ξ in 8-bit fields
      const bool eight_bit = module.kind == ModuleKind::Behaviour || spec->type == ParamType::Integer;
      if (eight_bit && (*value < 0 || *value > 255))
        return Error{tok(hit.at) + ": " + key + " " + named_as + " = " + std::string(*v) +
                     " does not fit AutoMoDe's 8-bit field 0..255"};
      if (!in_design_space(*spec, *value)) {
        const std::string domain = describe_domain(*spec);
        if (!opt_.lenient)
          return Error{tok(hit.at) + ": expected " + key + " " + named_as + " " + domain + " (design space), got " + got(v)};
        warnings_.push_back(tok(hit.at) + ": " + key + " " + named_as + " = " + std::string(*v) +
                            " outside the design space (" + domain + "); kept as AutoMoDe would use it");
      }
      params.set(key, *value);
    }

    for (const auto& spec : module.params) {
      if (params.get(std::string(spec.flag))) continue;
      const std::string flag = "--" + std::string(named() ? spec.named_flag : spec.flag) + suffix;
      return Error{tok(owner_at) + ": " + label + " needs '" + flag + "' (" + std::string(spec.flag) + " " +
                   std::string(spec.symbol) + ", " + describe_domain(spec) + "), not found in the slice of " + owner};
    }
    return std::nullopt;
  }

  Failure read_state(int i, PfsmState& state) {
    const std::string si = std::to_string(i);
    const std::string owner = "state " + si;
    const size_t begin = state_pos_[i], end = state_end(i);
    used_[begin] = true;

    auto behaviour = read_module(begin, ModuleKind::Behaviour);
    if (!behaviour) return behaviour.error();
    state.behaviour = (*behaviour)->id;
    if (auto e = read_params(begin, begin, end, si, owner, **behaviour, param_flags(behaviours(), *behaviour), state.params))
      return e;

    // outgoing edges: a state without --ni is absorbing
    auto n_at = find_unique(begin, end, "--n" + si, owner);
    if (!n_at) return n_at.error();
    if (*n_at == kNone) return std::nullopt;
    const size_t at = *n_at;
    used_[at] = true;
    const std::string expected = "expected a number of edges 0.." + std::to_string(opt_.max_edges);
    auto v = take_value(at);
    auto t = v ? parse_integral(*v) : std::nullopt;
    if (!t) return Error{tok(at) + ": " + expected + " (an integer), got " + got(v)};
    if (*t < 0 || *t > opt_.max_edges) return Error{tok(at) + ": " + expected + ", got " + got(v)};
    const int count = static_cast<int>(*t);
    edge_count_[i] = count;

    std::vector<size_t> edge_pos(count);
    for (int j = 0; j < count; ++j) {
      const std::string flag = "--n" + si + "x" + std::to_string(j);
      auto p = find_unique(begin, end, flag, owner);
      if (!p) return p.error();
      if (*p == kNone)
        return Error{tok(at) + ": " + std::to_string(count) + " edges announced, but '" + flag +
                     "' is missing from the slice of " + owner};
      edge_pos[j] = *p;
      if (j > 0 && edge_pos[j] < edge_pos[j - 1])
        return Error{tok(edge_pos[j]) + ": edges out of order, it stands before '--n" + si + "x" + std::to_string(j - 1) +
                     "' (token " + pos(edge_pos[j - 1]) + ")"};
    }
    state.edges.resize(count);
    for (int j = 0; j < count; ++j) {
      const size_t edge_begin = edge_pos[j], edge_end = j + 1 < count ? edge_pos[j + 1] : end;
      for (size_t idx = edge_begin; idx < edge_end; ++idx) edge_of_[idx] = j;
      if (auto e = read_edge(i, j, edge_begin, edge_end, state.edges[j])) return e;
    }
    return std::nullopt;
  }

  Failure read_edge(int i, int j, size_t begin, size_t end, PfsmEdge& edge) {
    const std::string ij = std::to_string(i) + "x" + std::to_string(j);
    const std::string owner = "edge " + ij;
    used_[begin] = true;

    // target: skip-self index in the numeric dialect, absolute state index otherwise
    const bool absolute = named() || opt_.legacy_absolute_targets;
    std::string what;
    if (absolute)
      what = "an absolute target state 0.." + std::to_string(k_ - 1) + " other than " + std::to_string(i);
    else if (k_ > 1)
      what = "a target 0.." + std::to_string(k_ - 2) + " (skip-self index among the other states)";
    else
      what = "no edge at all (state 0 is the only state, there is no target)";
    auto v = take_value(begin);
    auto t = v ? parse_integral(*v) : std::nullopt;
    if (!t) return Error{tok(begin) + ": expected " + what + " as an integer, got " + got(v)};
    if (absolute) {
      if (*t == i)
        return Error{tok(begin) + ": target " + std::to_string(*t) + " is state " + std::to_string(i) +
                     " itself; self-loops are refused"};
      if (*t < 0 || *t >= k_) return Error{tok(begin) + ": expected " + what + ", got " + got(v)};
      edge.target = static_cast<int>(*t);
    } else {
      if (*t < 0 || *t > k_ - 2)
        return Error{tok(begin) + ": expected " + what + ", got " + got(v) + "; " + std::string(kTargetHint)};
      edge.target = *t < i ? static_cast<int>(*t) : static_cast<int>(*t) + 1;
    }

    auto c_at = find_unique(begin, end, "--c" + ij, owner);
    if (!c_at) return c_at.error();
    if (*c_at == kNone) return Error{tok(begin) + ": " + owner + " needs '--c" + ij + " COND', not found in its slice"};
    used_[*c_at] = true;
    auto condition = read_module(*c_at, ModuleKind::Condition);
    if (!condition) return condition.error();
    edge.condition = (*condition)->id;
    return read_params(*c_at, begin, end, ij, owner, **condition, param_flags(conditions(), nullptr), edge.params);
  }

  // why a token that no lookup consumed does not belong where it stands
  std::string diagnose(size_t idx) const {
    const std::string_view t = toks_[idx];
    if (!looks_like_flag(t)) return "stray value, no flag takes it";
    auto f = parse_flag(t);
    if (!f) return "unknown flag";
    const bool named_stem = is_one_of(f->stem, behaviour_named_flags()) || is_one_of(f->stem, condition_named_flags());
    if (named_stem && !named())
      return "paper-dialect flag in a numeric-dialect string (the named dialect is chosen when a '--sN' value is a "
             "behaviour name)";
    // a state's slice: its edge count and its behaviour's parameters; an edge's: its target, its
    // condition and the condition's parameters (the module flags come from the registry)
    const bool state_flag = (f->stem == "n" || is_one_of(f->stem, behaviour_param_flags()) ||
                             is_one_of(f->stem, behaviour_named_flags())) && f->i >= 0 && f->j < 0;
    const bool edge_flag = (f->stem == "n" || f->stem == "c" || is_one_of(f->stem, condition_param_flags()) ||
                            is_one_of(f->stem, condition_named_flags())) && f->i >= 0 && f->j >= 0;
    if (!state_flag && !edge_flag) return "unknown flag";
    if (f->i >= k_)
      return "state index " + std::to_string(f->i) + " out of range 0.." + std::to_string(k_ - 1);
    const int here = state_of_[idx];
    std::string place = here < 0 ? "before '--s0'" : "in the slice of state " + std::to_string(here);
    if (here >= 0 && edge_of_[idx] >= 0) place = "in the slice of edge " + std::to_string(here) + "x" + std::to_string(edge_of_[idx]);
    if (state_flag) return "belongs to state " + std::to_string(f->i) + " but stands " + place;
    if (here == f->i && f->j >= edge_count_[f->i]) {
      const std::string si = std::to_string(f->i);
      return "edge index " + std::to_string(f->j) + " out of range, state " + si + " announces " +
             std::to_string(edge_count_[f->i]) + " edge(s) with '--n" + si + "'";
    }
    return "belongs to edge " + std::to_string(f->i) + "x" + std::to_string(f->j) + " but stands " + place;
  }

  Failure report_unused() {
    for (size_t idx = 0; idx < size(); ++idx) {
      if (used_[idx]) continue;
      const std::string message = tok(idx) + ": " + diagnose(idx);
      if (!opt_.lenient) return Error{message};
      // an ignored flag takes its value along
      std::string ignored = "; ignored (lenient)";
      if (looks_like_flag(toks_[idx]) && idx + 1 < size() && !used_[idx + 1] && !looks_like_flag(toks_[idx + 1])) {
        ignored = "; ignored with its value '" + message_excerpt(toks_[idx + 1]) + "' (lenient)";
        used_[idx + 1] = true;
      }
      warnings_.push_back(message + ignored);
    }
    return std::nullopt;
  }

  std::span<const std::string> toks_;
  const FsmReadOptions& opt_;
  FsmDialect dialect_ = FsmDialect::Numeric;
  std::vector<bool> used_;
  std::vector<int> state_of_;  // state slice of each token, -1 before --s0
  std::vector<int> edge_of_;   // edge slice of each token within its state, -1 outside
  std::vector<size_t> state_pos_;
  std::vector<int> edge_count_;
  std::vector<std::string> warnings_;
  size_t nstates_at_ = 0;
  int k_ = 0;
};

}  // namespace

Expected<FsmReadResult> read_fsm_tokens(std::span<const std::string> tokens, const FsmReadOptions& options) {
  return Reader(tokens, options).run();
}

Expected<FsmReadResult> read_fsm(std::string_view text, const FsmReadOptions& options) {
  std::vector<std::string> tokens;
  size_t p = 0;
  while (p < text.size()) {
    while (p < text.size() && std::isspace(static_cast<unsigned char>(text[p]))) ++p;
    const size_t begin = p;
    while (p < text.size() && !std::isspace(static_cast<unsigned char>(text[p]))) ++p;
    if (p > begin) tokens.emplace_back(text.substr(begin, p - begin));
  }
  return read_fsm_tokens(tokens, options);
}

}  // namespace automode
