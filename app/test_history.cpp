#include "app/test_history.h"

#include <QStringList>
#include <algorithm>

#include "views/study_boxplots.h"

namespace automode::studio {

size_t TestHistory::add(SeedTestResult result) {
  std::vector<size_t> ticked = tickedIndices();
  if (static_cast<int>(ticked.size()) >= kMaxTicked) entries_[ticked.front()].ticked = false;
  entries_.push_back({next_number_++, std::move(result), true});
  // a long session keeps every ticked test and the most recent ones
  while (entries_.size() > kMaxEntries) {
    auto it = std::find_if(entries_.begin(), entries_.end(), [](const TestHistoryEntry& e) { return !e.ticked; });
    if (it == entries_.end()) break;
    entries_.erase(it);
  }
  return entries_.size() - 1;
}

bool TestHistory::setTicked(size_t index, bool ticked) {
  if (index >= entries_.size()) return false;
  if (ticked && !entries_[index].ticked && static_cast<int>(tickedIndices().size()) >= kMaxTicked) return false;
  entries_[index].ticked = ticked;
  return true;
}

void TestHistory::clear() { entries_.clear(); }

std::vector<size_t> TestHistory::tickedIndices() const {
  std::vector<size_t> out;
  for (size_t k = 0; k < entries_.size(); ++k)
    if (entries_[k].ticked) out.push_back(k);
  return out;
}

QString TestHistory::label(size_t index) const {
  const TestHistoryEntry& e = entries_.at(index);
  return QStringLiteral("#%1 %2").arg(e.number).arg(design_label(e.result.design_name, e.result.design, 18));
}

std::vector<views::BoxSeries> TestHistory::comparisonSeries() const {
  std::vector<views::BoxSeries> out;
  size_t colour = 0;
  for (size_t k : tickedIndices()) {
    const SeedTestResult& r = entries_[k].result;
    views::BoxSeries s = views::box_series(label(k), r.valid_scores(), views::BoxWidth::Wide, views::method_colour(colour++));
    s.points = r.valid_scores();
    out.push_back(std::move(s));
  }
  return out;
}

views::BoxplotOptions TestHistory::comparisonOptions() const {
  views::BoxplotOptions o;
  QStringList tasks;
  bool all_min = true, any = false;
  for (size_t k : tickedIndices()) {
    const SeedTestResult& r = entries_[k].result;
    any = true;
    all_min = all_min && !r.maximise;
    if (!tasks.contains(r.task_id)) tasks << r.task_id;
  }
  o.lower_is_better = any && all_min;
  o.y_label = QStringLiteral("F");
  if (tasks.size() == 1) o.title = QObject::tr("F on %1").arg(tasks[0]);
  else if (tasks.size() > 1) o.title = QObject::tr("different tasks: %1").arg(tasks.join(QStringLiteral(", ")));
  return o;
}

}  // namespace automode::studio
