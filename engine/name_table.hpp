#pragma once
// A choice's words beside its enum: the table every reader and writer of a
// scene's choices uses (engine/names.hpp, engine/coupling/drag_law.hpp,
// porosity_kernel.hpp).

#include <array>
#include <string_view>
#include <utility>

namespace pneumap {

template <class E, std::size_t N>
using NameTable = std::array<std::pair<std::string_view, E>, N>;

template <class E, std::size_t N>
constexpr std::string_view name_of(const NameTable<E, N>& table, E value) {
  for (const auto& [text, v] : table)
    if (v == value) return text;
  return "?";
}

}  // namespace pneumap
