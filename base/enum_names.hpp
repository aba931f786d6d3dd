#pragma once
// Enums with the names they have in files and on command lines: one table per
// enum, read both ways, so a name and its value cannot drift apart and code
// compares values, never strings.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace micro3d {

template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

template <typename E, std::size_t N>
using EnumNames = std::array<EnumName<E>, N>;

// The name of `value`; empty for a value the table lacks.
template <typename E, std::size_t N>
constexpr std::string_view name_of(const EnumNames<E, N>& table, E value) {
  for (const auto& entry : table)
    if (entry.value == value) return entry.name;
  return {};
}

template <typename E, std::size_t N>
constexpr std::optional<E> value_named(const EnumNames<E, N>& table, std::string_view name) {
  for (const auto& entry : table)
    if (entry.name == name) return entry.value;
  return std::nullopt;
}

// Every name, in the table's order (for CLI11's IsMember and MapReader::choice).
template <typename E, std::size_t N>
std::vector<std::string> names_of(const EnumNames<E, N>& table) {
  std::vector<std::string> names;
  for (const auto& entry : table) names.emplace_back(entry.name);
  return names;
}

// "a, b, c" for help texts and messages.
template <typename E, std::size_t N>
std::string name_list(const EnumNames<E, N>& table) {
  std::string list;
  for (const auto& entry : table) list.append(list.empty() ? "" : ", ").append(entry.name);
  return list;
}

}  // namespace micro3d
