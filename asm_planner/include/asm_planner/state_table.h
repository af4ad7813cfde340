/// @file state_table.h
/// Structure states as compact bitsets (bit i = component i installed), interned in one flat
/// array: a state costs `words()` 64-bit words plus a hash slot, with no per-state heap object.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace asm_planner
{
using Word = uint64_t;

/// Bit helpers over a state of `n` words.
inline bool testBit(const Word* s, int i)
{
  return (s[i >> 6] >> (i & 63)) & 1u;
}
inline void setBit(Word* s, int i)
{
  s[i >> 6] |= Word(1) << (i & 63);
}
inline void clearBit(Word* s, int i)
{
  s[i >> 6] &= ~(Word(1) << (i & 63));
}
int popcount(const Word* s, int words);
bool equalStates(const Word* a, const Word* b, int words);
uint64_t hashState(const Word* s, int words);

/// Interning table: every distinct state gets a dense id 0, 1, 2, ... in insertion order.
class StateTable
{
 public:
  static constexpr uint32_t NONE = 0xffffffffu;

  /// A table for states of `components` bits.
  explicit StateTable(int components);

  int words() const { return words_; }
  std::size_t size() const { return count_; }
  /// Id of `s`, adding it when new (`inserted` tells which). Invalidates pointers from state().
  uint32_t intern(const Word* s, bool* inserted = nullptr);
  /// Id of `s`, or NONE.
  uint32_t find(const Word* s) const;
  /// The words of state `id` (valid until the next intern()).
  const Word* state(uint32_t id) const { return &data_[static_cast<std::size_t>(id) * words_]; }
  /// Bytes held by the table.
  std::size_t memoryBytes() const;
  void clear();

 private:
  void grow();

  int words_;
  std::size_t count_ = 0;
  std::vector<Word> data_;
  std::vector<uint32_t> slots_;
  std::size_t mask_;
};

}  // namespace asm_planner
