// The analyses combinations share (search_reuse.hpp).
#include "propopt/studies/search/search_reuse.hpp"

namespace propopt {

std::string analysis_key(const std::vector<CaseSetting>& settings) {
  std::vector<CaseSetting> analysis;
  for (const auto& s : settings)
    if (s.key.rfind("optimization.", 0) != 0) analysis.push_back(s);
  return combination_text(analysis);
}

SearchReuse::SearchReuse(const std::vector<std::string>& keys) {
  for (const auto& k : keys) {
    auto& e = entries_[k];
    if (!e) e = std::make_shared<Entry>();
    ++e->pending;
  }
}

std::shared_ptr<SharedAnalysis> SearchReuse::acquire(const std::string& key,
                                                     const std::function<void(SharedAnalysis&)>& build) {
  std::shared_ptr<Entry> e;
  {
    const std::lock_guard lock(mutex_);
    auto& slot = entries_[key];
    if (!slot) slot = std::make_shared<Entry>();  // a key not announced: built, kept until released
    e = slot;
  }
  bool first = false;
  std::call_once(e->built, [&] {
    first = true;
    build(*e->shared);
  });
  if (!first) {
    const std::lock_guard lock(mutex_);
    ++reused_;
  }
  return e->shared;
}

void SearchReuse::release(const std::string& key) {
  const std::lock_guard lock(mutex_);
  const auto it = entries_.find(key);
  if (it == entries_.end()) return;
  if (it->second->pending > 0) --it->second->pending;
  if (it->second->pending == 0) entries_.erase(it);
}

std::size_t SearchReuse::reused() const {
  const std::lock_guard lock(mutex_);
  return reused_;
}

}  // namespace propopt
