#include "augur/reasoning/mask_search.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <thread>

#include "augur/reasoning/recoding.h"

namespace augur::reasoning {
namespace {

// Masks have at most this many inputs in a search: C(cells, 16) is far beyond any
// exhaustive search anyway.
constexpr int kMaxInputs = 16;
constexpr std::uint64_t kMaxBins = std::uint64_t{1} << 26;

// One evaluated mask, by the indices of its cells in the candidate's allowed list.
struct Scored {
  double q = -std::numeric_limits<double>::infinity();
  MaskQuality quality{};
  int inputs = 0;
  std::array<std::uint8_t, kMaxInputs> cells{};
  bool valid() const { return inputs > 0; }
};

bool SameQ(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max({1.0, std::abs(a), std::abs(b)}); }

// The total order of DESIGN §4: higher Q, then lower complexity, then row-major first.
bool Better(const Scored& a, const Scored& b) {
  if (!b.valid()) return a.valid();
  if (!a.valid()) return false;
  if (!SameQ(a.q, b.q)) return a.q > b.q;
  if (a.inputs != b.inputs) return a.inputs < b.inputs;
  return std::lexicographical_compare(a.cells.begin(), a.cells.begin() + a.inputs, b.cells.begin(),
                                      b.cells.begin() + b.inputs);
}

struct Ranking {
  Scored best, second;
  std::vector<Scored> per_complexity;  // index = inputs
  std::int64_t masks = 0;

  explicit Ranking(int max_inputs) : per_complexity(max_inputs + 1) {}
  void Add(const Scored& s) {
    ++masks;
    Offer(s);
  }
  void Merge(const Ranking& other) {
    masks += other.masks;
    Offer(other.best);
    Offer(other.second);
    for (std::size_t k = 1; k < per_complexity.size(); ++k)
      if (Better(other.per_complexity[k], per_complexity[k])) per_complexity[k] = other.per_complexity[k];
  }

 private:
  void Offer(const Scored& s) {
    if (!s.valid()) return;
    if (Better(s, best)) {
      second = best;
      best = s;
    } else if (Better(s, second)) {
      second = s;
    }
    if (Better(s, per_complexity[s.inputs])) per_complexity[s.inputs] = s;
  }
};

// What a search over one candidate reads: per allowed cell a pointer to its column's
// digits (level minus the column's lowest level) shifted by the cell's row, so window w
// reads digit[w]; and the output's digits as the least significant digit of every code.
struct Problem {
  int windows = 0;
  int max_inputs = 0;
  int output_radix = 0;
  int output_levels = 0;
  int n_var = 0;
  int candidate_rows = 0;
  QualityMeasure measure = QualityMeasure::kTableComplexity;
  std::vector<const std::uint8_t*> digits;   // per allowed cell
  std::vector<std::uint32_t> radix;          // per allowed cell
  std::vector<double> legal;                 // per allowed cell: regular levels
  std::vector<int> cell_row;                 // per allowed cell
  std::vector<std::uint32_t> output_digits;  // per window
  const std::vector<double>* nlogn = nullptr;
};

std::uint64_t MaxBins(const Problem& p) {
  std::uint64_t bins = static_cast<std::uint64_t>(p.output_radix);
  std::vector<std::uint32_t> sorted = p.radix;
  std::sort(sorted.rbegin(), sorted.rend());
  for (int k = 0; k < p.max_inputs && k < static_cast<int>(sorted.size()); ++k) bins *= sorted[k];
  return bins;
}

constexpr int kBatch = 4;

// Extends a mask by one cell: the codes parent[w] + digit[w] * mult of every window go
// to `child` (the parent of the next level) and are counted into tables[0..bins). Four
// interleaved tables (tables + k * slot), one per window modulo 4, are counted and then
// summed into the first: consecutive rows of real data often share a state, and
// incrementing one counter back to back waits for the previous store each time.
template <class Code>
void ExtendAndCount(const Code* parent, const std::uint8_t* __restrict__ digit, std::uint32_t mult, int windows,
                    std::uint32_t bins, std::uint32_t* __restrict__ tables, std::uint64_t slot,
                    Code* __restrict__ child) {
  std::uint32_t* __restrict__ counts = tables;
  std::uint32_t* __restrict__ c1 = tables + slot;
  std::uint32_t* __restrict__ c2 = tables + 2 * slot;
  std::uint32_t* __restrict__ c3 = tables + 3 * slot;
  std::fill(counts, counts + bins, 0u);
  std::fill(c1, c1 + bins, 0u);
  std::fill(c2, c2 + bins, 0u);
  std::fill(c3, c3 + bins, 0u);
  int w = 0;
  for (; w + 4 <= windows; w += 4) {
    const Code a = static_cast<Code>(parent[w] + digit[w] * mult);
    const Code b = static_cast<Code>(parent[w + 1] + digit[w + 1] * mult);
    const Code c = static_cast<Code>(parent[w + 2] + digit[w + 2] * mult);
    const Code d = static_cast<Code>(parent[w + 3] + digit[w + 3] * mult);
    child[w] = a;
    child[w + 1] = b;
    child[w + 2] = c;
    child[w + 3] = d;
    ++counts[a];
    ++c1[b];
    ++c2[c];
    ++c3[d];
  }
  for (; w < windows; ++w) {
    const Code a = static_cast<Code>(parent[w] + digit[w] * mult);
    child[w] = a;
    ++counts[a];
  }
  for (std::uint32_t i = 0; i < bins; ++i) counts[i] += c1[i] + c2[i] + c3[i];
}

// Counts the codes parent[w] + digit[w] * mult of a mask with no children into
// `counts`, which the caller has cleared.
template <class Code>
void CountExtension(const Code* __restrict__ parent, const std::uint8_t* __restrict__ digit, std::uint32_t mult,
                    int windows, std::uint32_t* __restrict__ counts) {
  for (int w = 0; w < windows; ++w) ++counts[parent[w] + digit[w] * mult];
}

// Counts four masks that differ only in their last cell (digits[0..3]) in one pass
// over the parent's codes, into four cleared tables: the codes are read once and the
// CPU gets four independent increment streams.
template <class Code>
void CountFourExtensions(const Code* __restrict__ parent, const std::uint8_t* const* digits, std::uint32_t mult,
                         int windows, std::uint32_t* const* tables) {
  std::uint32_t* __restrict__ h0 = tables[0];
  std::uint32_t* __restrict__ h1 = tables[1];
  std::uint32_t* __restrict__ h2 = tables[2];
  std::uint32_t* __restrict__ h3 = tables[3];
  const std::uint8_t* __restrict__ d0 = digits[0];
  const std::uint8_t* __restrict__ d1 = digits[1];
  const std::uint8_t* __restrict__ d2 = digits[2];
  const std::uint8_t* __restrict__ d3 = digits[3];
  for (int w = 0; w < windows; ++w) {
    const std::uint32_t code = parent[w];
    ++h0[code + d0[w] * mult];
    ++h1[code + d1[w] * mult];
    ++h2[code + d2[w] * mult];
    ++h3[code + d3[w] * mult];
  }
}

// A behaviour table's sums over its input states (the output digit least significant):
// Σ_i (n_i log2 n_i − Σ_o n_io log2 n_io), N·H_m; and the states' observations counted
// up to 5 each, the observation ratio's numerator.
struct TableSums {
  double entropy = 0.0;
  double observed = 0.0;
};

TableSums SumTable(const std::uint32_t* counts, std::uint32_t bins, std::uint32_t radix,
                   const std::vector<double>& nlogn) {
  TableSums sums;
  for (std::uint32_t base = 0; base < bins; base += radix) {
    std::uint32_t n_i = 0;
    double inner = 0.0;
    for (std::uint32_t o = 0; o < radix; ++o) {
      const std::uint32_t n = counts[base + o];
      n_i += n;
      inner += nlogn[n];
    }
    if (n_i == 0) continue;
    sums.observed += n_i >= 5 ? 5.0 : static_cast<double>(n_i);
    sums.entropy += nlogn[n_i] - inner;
  }
  return sums;
}

// The depth-first walk over one subtree: all masks whose first cell is `first`. A
// mask's codes are its parent's plus one digit; the last level of the tree (the most
// complex masks, most of the work) is counted four masks per pass over the parent's
// codes (see VisitLeaves).
// Code is uint16 when every code fits, halving the memory traffic.
template <class Code>
class Walker {
 public:
  Walker(const Problem& p, Ranking& ranking) : p_(p), ranking_(ranking) {
    codes_.resize(static_cast<std::size_t>(p.max_inputs));
    for (auto& c : codes_) c.resize(static_cast<std::size_t>(p.windows));
    base_.assign(p.output_digits.begin(), p.output_digits.end());
    slot_ = MaxBins(p);
    hist_.resize(slot_ * kBatch);
  }

  void Run(int first) { Visit(0, base_.data(), static_cast<std::uint32_t>(p_.output_radix), first, 1.0); }

 private:
  int cells() const { return static_cast<int>(p_.digits.size()); }

  void Visit(int depth, const Code* parent, std::uint32_t mult, int cell, double legal) {
    current_.cells[depth] = static_cast<std::uint8_t>(cell);
    current_.inputs = depth + 1;
    const std::uint32_t bins = mult * p_.radix[cell];
    const bool has_children = depth + 1 < p_.max_inputs && cell + 1 < cells();
    std::uint32_t* counts = hist_.data();
    if (has_children) {
      ExtendAndCount(parent, p_.digits[cell], mult, p_.windows, bins, counts, slot_, codes_[depth].data());
    } else {
      std::fill(counts, counts + bins, 0u);
      CountExtension(parent, p_.digits[cell], mult, p_.windows, counts);
    }
    const double child_legal = legal * p_.legal[cell];
    Score(counts, bins, child_legal);
    if (!has_children) return;
    const Code* child = codes_[depth].data();
    if (depth + 2 == p_.max_inputs) {
      VisitLeaves(depth + 1, child, bins, cell + 1, child_legal);
    } else {
      for (int next = cell + 1; next < cells(); ++next) Visit(depth + 1, child, bins, next, child_legal);
    }
    current_.inputs = depth + 1;
  }

  // The last level: masks differing only in their last cell share the parent's codes,
  // so they are counted kBatch at a time.
  void VisitLeaves(int depth, const Code* parent, std::uint32_t mult, int first, double legal) {
    for (int j = first; j < cells(); j += kBatch) {
      const int n = std::min(kBatch, cells() - j);
      std::uint32_t* slot[kBatch];
      for (int b = 0; b < n; ++b) {
        slot[b] = hist_.data() + static_cast<std::size_t>(b) * slot_;
        std::fill(slot[b], slot[b] + static_cast<std::size_t>(mult * p_.radix[j + b]), 0u);
      }
      if (n == kBatch) {
        CountFourExtensions(parent, &p_.digits[j], mult, p_.windows, slot);
      } else {
        for (int b = 0; b < n; ++b) CountExtension(parent, p_.digits[j + b], mult, p_.windows, slot[b]);
      }
      for (int b = 0; b < n; ++b) {
        current_.cells[depth] = static_cast<std::uint8_t>(j + b);
        current_.inputs = depth + 1;
        Score(slot[b], mult * p_.radix[j + b], legal * p_.legal[j + b]);
      }
    }
  }

  void Score(const std::uint32_t* counts, std::uint32_t bins, double legal_states) {
    const TableSums sums = SumTable(counts, bins, static_cast<std::uint32_t>(p_.output_radix), *p_.nlogn);
    const double h_m = std::max(0.0, sums.entropy / p_.windows);
    const int inputs = current_.inputs;
    int top_row = p_.candidate_rows - 1;
    for (int k = 0; k < inputs; ++k) top_row = std::min(top_row, p_.cell_row[current_.cells[k]]);
    const MaskShape shape{p_.n_var, inputs + 1, p_.candidate_rows - top_row, p_.candidate_rows};
    current_.quality = QualityOf(p_.measure, shape, h_m, p_.output_levels, sums.observed / (5.0 * legal_states));
    current_.q = current_.quality.q;
    ranking_.Add(current_);
  }

  const Problem& p_;
  Ranking& ranking_;
  std::vector<std::vector<Code>> codes_;  // per depth: the codes of the current mask
  std::vector<Code> base_;                // the output digits: the codes of "no input"
  std::uint64_t slot_ = 0;                // bins of the largest table
  std::vector<std::uint32_t> hist_;       // kBatch tables of slot_ bins
  Scored current_;
};

// Runs subtrees with uint16 codes when they fit, else uint32.
class SubtreeRunner {
 public:
  SubtreeRunner(const Problem& p, Ranking& ranking) {
    if (MaxBins(p) <= 65536)
      narrow_.emplace(p, ranking);
    else
      wide_.emplace(p, ranking);
  }
  void Run(int first) {
    if (narrow_)
      narrow_->Run(first);
    else
      wide_->Run(first);
  }

 private:
  std::optional<Walker<std::uint16_t>> narrow_;
  std::optional<Walker<std::uint32_t>> wide_;
};

struct Prepared {
  std::vector<std::vector<std::uint8_t>> digit_columns;  // level - lowest level, per column
  std::vector<std::uint8_t> lowest;                      // per column
  std::vector<std::uint32_t> radix;                      // per column: levels present
};

Prepared PrepareColumns(const QualitativeSeries& series) {
  Prepared out;
  for (int c = 0; c < series.columns(); ++c) {
    const auto column = series.column(c);
    const auto [lo, hi] = std::minmax_element(column.begin(), column.end());
    std::vector<std::uint8_t> digits(column.size());
    for (std::size_t i = 0; i < column.size(); ++i) digits[i] = static_cast<std::uint8_t>(column[i] - *lo);
    out.digit_columns.push_back(std::move(digits));
    out.lowest.push_back(*lo);
    out.radix.push_back(static_cast<std::uint32_t>(*hi - *lo + 1));
  }
  return out;
}

Status CheckSearch(const SourceModel& model, const QualitativeSeries& series, const MaskCandidate& candidate,
                   const SearchOptions& options) {
  if (series.columns() != model.size())
    return Status::InvalidArgument("the series has " + std::to_string(series.columns()) +
                                   " columns, the source model " + std::to_string(model.size()));
  for (int c = 0; c < model.size(); ++c)
    if (series.levels(c) != model.variable(c).levels)
      return Status::InvalidArgument("column '" + model.variable(c).name + "' has " + std::to_string(series.levels(c)) +
                                     " levels in the series, " + std::to_string(model.variable(c).levels) +
                                     " in the model");
  if (candidate.columns() != series.columns())
    return Status::InvalidArgument("mask candidate has the wrong shape: " + std::to_string(candidate.columns()) +
                                   " columns for " + std::to_string(series.columns()) + " variables");
  if (series.rows() == 0) return Status::InvalidArgument("mask search on an empty series");
  if (series.rows() <= candidate.depth())
    return Status::InvalidArgument("the series of " + std::to_string(series.rows()) +
                                   " rows is too short for a candidate of depth " + std::to_string(candidate.depth()));
  if (options.max_complexity < 2)
    return Status::InvalidArgument("max_complexity must be at least 2, got " + std::to_string(options.max_complexity));
  if (options.max_complexity - 1 > kMaxInputs)
    return Status::InvalidArgument("max_complexity above " + std::to_string(kMaxInputs + 1));
  if (candidate.allowed_inputs().empty()) return Status::InvalidArgument("the mask candidate allows no inputs");
  if (candidate.allowed_inputs().size() > 255)
    return Status::InvalidArgument("the mask candidate allows more than 255 inputs");
  if (options.workers < 1 || options.workers > 256)
    return Status::InvalidArgument("workers must be 1..256, got " + std::to_string(options.workers));
  return Status::Ok();
}

Problem MakeProblem(const SourceModel& model, const QualitativeSeries& series, const MaskCandidate& candidate,
                    const SearchOptions& options, const Prepared& prepared, const std::vector<double>& nlogn) {
  Problem p;
  p.windows = series.rows() - candidate.depth();
  p.max_inputs = std::min<int>(options.max_complexity - 1, static_cast<int>(candidate.allowed_inputs().size()));
  const int out_col = candidate.output().column;
  p.output_radix = static_cast<int>(prepared.radix[out_col]);
  p.output_levels = model.variable(out_col).levels;
  p.n_var = model.size();
  p.candidate_rows = candidate.rows();
  p.measure = options.measure;
  for (const auto& cell : candidate.allowed_inputs()) {
    p.digits.push_back(prepared.digit_columns[cell.column].data() + cell.row);
    p.radix.push_back(prepared.radix[cell.column]);
    p.legal.push_back(model.variable(cell.column).levels);
    p.cell_row.push_back(cell.row);
  }
  const auto& out = prepared.digit_columns[out_col];
  p.output_digits.assign(out.begin() + candidate.depth(), out.end());
  p.nlogn = &nlogn;
  return p;
}

Result<RankedMask> ToRanked(const SourceModel& model, const MaskCandidate& candidate, const Scored& s) {
  std::vector<MaskCell> cells;
  for (int k = 0; k < s.inputs; ++k) cells.push_back(candidate.allowed_inputs()[s.cells[k]]);
  auto mask = Mask::FromCells(model, candidate.rows(), std::move(cells), candidate.output());
  if (!mask.ok()) return mask.status().WithContext("internal: a searched mask is invalid");
  return RankedMask{std::move(*mask), s.quality};
}

}  // namespace

Result<std::vector<MaskCandidate>> OmhisCandidates(const SourceModel& model, int depth) {
  if (depth < 0) return Status::InvalidArgument("omhis: negative depth " + std::to_string(depth));
  std::vector<MaskCandidate> out;
  for (int output : model.output_columns()) {
    MaskMatrix m = MaskMatrix::Constant(depth + 1, model.size(), -1);
    for (int c = 0; c < model.size(); ++c)
      if (model.is_output(c)) m(depth, c) = 0;
    m(depth, output) = 1;
    AUGUR_ASSIGN_OR_RETURN(auto candidate, MaskCandidate::Create(model, m));
    out.push_back(std::move(candidate));
  }
  return out;
}

std::int64_t MasksInSearch(const MaskCandidate& candidate, int max_complexity) {
  const std::int64_t n = static_cast<std::int64_t>(candidate.allowed_inputs().size());
  std::int64_t total = 0, binomial = 1;
  for (std::int64_t k = 1; k <= std::min<std::int64_t>(n, max_complexity - 1); ++k) {
    binomial = binomial * (n - k + 1) / k;
    total += binomial;
  }
  return total;
}

Result<MaskSearchResult> SearchOptimalMask(const SourceModel& model, const QualitativeSeries& series,
                                           const MaskCandidate& candidate, const SearchOptions& options) {
  AUGUR_ASSIGN_OR_RETURN(auto results,
                         SearchOptimalMasks(model, series, std::span<const MaskCandidate>(&candidate, 1), options));
  return std::move(results.front());
}

namespace {

// The subtrees (candidate, first cell) the workers take; the biggest come first so the
// workers finish together.
struct Task {
  int candidate;
  int first;
};

std::vector<Task> Tasks(std::span<const MaskCandidate> candidates) {
  std::vector<Task> tasks;
  for (int first = 0; first < 256; ++first)
    for (std::size_t c = 0; c < candidates.size(); ++c)
      if (first < static_cast<int>(candidates[c].allowed_inputs().size()))
        tasks.push_back({static_cast<int>(c), first});
  return tasks;
}

// Runs the tasks on `workers` threads, each taking the next task left: the rankings of
// each worker, per candidate (rankings[worker][candidate]).
std::vector<std::vector<Ranking>> RunTasks(const std::vector<Problem>& problems, const std::vector<Task>& tasks,
                                           int workers, int max_inputs) {
  std::vector<std::vector<Ranking>> rankings(workers, std::vector<Ranking>(problems.size(), Ranking(max_inputs)));
  std::atomic<std::size_t> next{0};
  auto work = [&](int worker) {
    std::vector<std::optional<SubtreeRunner>> walkers(problems.size());
    for (std::size_t t; (t = next.fetch_add(1)) < tasks.size();) {
      const Task task = tasks[t];
      auto& walker = walkers[task.candidate];
      if (!walker) walker.emplace(problems[task.candidate], rankings[worker][task.candidate]);
      walker->Run(task.first);
    }
  };
  if (workers == 1) {
    work(0);
  } else {
    std::vector<std::thread> threads;
    for (int w = 0; w < workers; ++w) threads.emplace_back(work, w);
    for (auto& thread : threads) thread.join();
  }
  return rankings;
}

// One candidate's result from the workers' rankings of it: the optimum, the runner-up,
// the best mask of each complexity, and eq. 4.1's warning.
Result<MaskSearchResult> ResultOf(const SourceModel& model, const QualitativeSeries& series,
                                  const MaskCandidate& candidate, const Problem& problem,
                                  const std::vector<std::vector<Ranking>>& rankings, std::size_t c) {
  Ranking total = rankings[0][c];
  for (std::size_t w = 1; w < rankings.size(); ++w) total.Merge(rankings[w][c]);
  AUGUR_ASSIGN_OR_RETURN(auto optimum, ToRanked(model, candidate, total.best));
  MaskSearchResult result{std::move(optimum), std::nullopt, {}, total.masks, total.masks * problem.windows,
                          std::nullopt};
  if (total.second.valid()) {
    AUGUR_ASSIGN_OR_RETURN(auto second, ToRanked(model, candidate, total.second));
    result.runner_up = std::move(second);
  }
  for (std::size_t k = 1; k < total.per_complexity.size(); ++k) {
    if (!total.per_complexity[k].valid()) continue;
    AUGUR_ASSIGN_OR_RETURN(auto best, ToRanked(model, candidate, total.per_complexity[k]));
    result.history.push_back(std::move(best));
  }
  // Eq. 4.1 for the most complex masks: the output and the inputs with most levels.
  std::vector<int> levels{problem.output_levels};
  std::vector<double> legal = problem.legal;
  std::sort(legal.rbegin(), legal.rend());
  for (int k = 0; k < problem.max_inputs; ++k) levels.push_back(static_cast<int>(legal[k]));
  result.data_size_warning = DataSizeWarning(series.rows(), levels);
  return result;
}

}  // namespace

Result<std::vector<MaskSearchResult>> SearchOptimalMasks(const SourceModel& model, const QualitativeSeries& series,
                                                         std::span<const MaskCandidate> candidates,
                                                         const SearchOptions& options) {
  if (candidates.empty()) return Status::InvalidArgument("mask search without candidates");
  for (const auto& candidate : candidates) AUGUR_RETURN_IF_ERROR(CheckSearch(model, series, candidate, options));

  const Prepared prepared = PrepareColumns(series);
  std::vector<double> nlogn(static_cast<std::size_t>(series.rows()) + 1, 0.0);
  for (std::size_t n = 1; n < nlogn.size(); ++n) nlogn[n] = static_cast<double>(n) * std::log2(static_cast<double>(n));

  std::vector<Problem> problems;
  for (const auto& candidate : candidates) {
    problems.push_back(MakeProblem(model, series, candidate, options, prepared, nlogn));
    std::uint64_t bins = static_cast<std::uint64_t>(problems.back().output_radix);
    std::vector<std::uint32_t> sorted = problems.back().radix;
    std::sort(sorted.rbegin(), sorted.rend());
    for (int k = 0; k < problems.back().max_inputs; ++k) {
      bins *= sorted[k];
      if (bins > kMaxBins)
        return Status::InvalidArgument(
            "mask search: the behaviour table of the most complex masks "
            "would exceed 2^26 states (too many levels or inputs)");
    }
  }

  const std::vector<Task> tasks = Tasks(candidates);
  const int workers = std::min<int>(options.workers, static_cast<int>(tasks.size()));
  const auto rankings = RunTasks(problems, tasks, workers, options.max_complexity - 1);
  std::vector<MaskSearchResult> out;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    AUGUR_ASSIGN_OR_RETURN(auto result, ResultOf(model, series, candidates[c], problems[c], rankings, c));
    out.push_back(std::move(result));
  }
  return out;
}

}  // namespace augur::reasoning
