#include "asm_planner/dead_ends.h"

namespace asm_planner
{
DeadEnds::DeadEnds(int components, int approaches, int words)
    : components_(components),
      approaches_(approaches),
      words_(words),
      sets_(static_cast<std::size_t>(components) * approaches)
{
}

bool DeadEnds::holds(const Word* big, const Word* small) const
{
  for (int w = 0; w < words_; ++w)
    if ((small[w] & ~big[w]) != 0)
      return false;
  return true;
}

void DeadEnds::add(const Word* state, int component, int approach)
{
  if (component < 0 || component >= components_ || approach < 0 || approach >= approaches_)
    return;
  std::vector<Word>& sets = sets_[static_cast<std::size_t>(component) * approaches_ + approach];
  for (std::size_t i = 0; i < sets.size(); i += words_)
    if (holds(state, &sets[i]))
      return;
  std::vector<Word> kept;
  kept.reserve(sets.size() + words_);
  for (std::size_t i = 0; i < sets.size(); i += words_)
    if (!holds(&sets[i], state))
      kept.insert(kept.end(), sets.begin() + i, sets.begin() + i + words_);
  kept.insert(kept.end(), state, state + words_);
  sets.swap(kept);
}

int DeadEnds::deadComponent(const Word* state) const
{
  for (int c = 0; c < components_; ++c)
  {
    if (testBit(state, c))
      continue;
    bool all = approaches_ > 0;
    for (int a = 0; a < approaches_ && all; ++a)
    {
      const std::vector<Word>& sets = sets_[static_cast<std::size_t>(c) * approaches_ + a];
      bool cut = false;
      for (std::size_t i = 0; i < sets.size() && !cut; i += words_)
        cut = holds(state, &sets[i]);
      all = cut;
    }
    if (all)
      return c;
  }
  return -1;
}

std::size_t DeadEnds::size() const
{
  std::size_t n = 0;
  for (const std::vector<Word>& sets : sets_)
    n += sets.size() / (words_ > 0 ? words_ : 1);
  return n;
}

}  // namespace asm_planner
