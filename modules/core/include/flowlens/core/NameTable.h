#pragma once
// An enum's values and their names in one table, for the name/parse pairs that options, file
// formats and messages need:
//   constexpr std::pair<Shape, const char*> kShapeNames[] = {{Shape::Ball, "ball"}, ...};
//   nameIn(kShapeNames, Shape::Ball) == "ball"; parseIn(kShapeNames, "ball") == Shape::Ball;
//   namesIn(kShapeNames) == "ball, box" (for the error that says what is known);
//   nameListIn(kShapeNames) == {"ball", "box"} (for an option's choices).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace flowlens {

template <typename E, std::size_t N>
std::string nameIn(const std::pair<E, const char*> (&table)[N], E value) {
  for (const auto& [v, name] : table)
    if (v == value) return name;
  return "?";
}

template <typename E, std::size_t N>
std::optional<E> parseIn(const std::pair<E, const char*> (&table)[N], std::string_view name) {
  for (const auto& [v, known] : table)
    if (name == known) return v;
  return std::nullopt;
}

template <typename E, std::size_t N>
std::string namesIn(const std::pair<E, const char*> (&table)[N]) {
  std::string names;
  for (const auto& entry : table) names += (names.empty() ? "" : ", ") + std::string(entry.second);
  return names;
}

template <typename E, std::size_t N>
std::vector<std::string> nameListIn(const std::pair<E, const char*> (&table)[N]) {
  std::vector<std::string> names;
  for (const auto& entry : table) names.emplace_back(entry.second);
  return names;
}

}  // namespace flowlens
