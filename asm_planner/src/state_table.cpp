#include "asm_planner/state_table.h"

#include <cstring>

namespace asm_planner
{
int popcount(const Word* s, int words)
{
  int n = 0;
  for (int i = 0; i < words; ++i)
    n += __builtin_popcountll(s[i]);
  return n;
}

bool equalStates(const Word* a, const Word* b, int words)
{
  return std::memcmp(a, b, sizeof(Word) * static_cast<std::size_t>(words)) == 0;
}

uint64_t hashState(const Word* s, int words)
{
  uint64_t h = 0x9e3779b97f4a7c15ull;
  for (int i = 0; i < words; ++i)
  {
    uint64_t x = s[i] + h;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    h = x ^ (x >> 31);
  }
  return h;
}

StateTable::StateTable(int components)
    : words_(components > 0 ? (components + 63) / 64 : 1), slots_(1024, NONE), mask_(1023)
{
}

uint32_t StateTable::find(const Word* s) const
{
  std::size_t slot = hashState(s, words_) & mask_;
  while (slots_[slot] != NONE)
  {
    if (equalStates(state(slots_[slot]), s, words_))
      return slots_[slot];
    slot = (slot + 1) & mask_;
  }
  return NONE;
}

uint32_t StateTable::intern(const Word* s, bool* inserted)
{
  if ((count_ + 1) * 10 > slots_.size() * 7)
    grow();
  std::size_t slot = hashState(s, words_) & mask_;
  while (slots_[slot] != NONE)
  {
    if (equalStates(state(slots_[slot]), s, words_))
    {
      if (inserted)
        *inserted = false;
      return slots_[slot];
    }
    slot = (slot + 1) & mask_;
  }
  const uint32_t id = static_cast<uint32_t>(count_++);
  data_.insert(data_.end(), s, s + words_);
  slots_[slot] = id;
  if (inserted)
    *inserted = true;
  return id;
}

void StateTable::grow()
{
  std::vector<uint32_t> old;
  old.swap(slots_);
  slots_.assign(old.size() * 2, NONE);
  mask_ = slots_.size() - 1;
  for (uint32_t id : old)
  {
    if (id == NONE)
      continue;
    std::size_t slot = hashState(state(id), words_) & mask_;
    while (slots_[slot] != NONE)
      slot = (slot + 1) & mask_;
    slots_[slot] = id;
  }
}

std::size_t StateTable::memoryBytes() const
{
  return data_.capacity() * sizeof(Word) + slots_.capacity() * sizeof(uint32_t);
}

void StateTable::clear()
{
  count_ = 0;
  data_.clear();
  slots_.assign(1024, NONE);
  mask_ = 1023;
}

}  // namespace asm_planner
