// How the field table reaches into the settings: each number field names the member it binds to,
// each block the member that holds its settings. Binding, the resolved mission, the path resolver
// (vary:, --vary, optimize) and the range check all go through these, so a key's member is written
// down once, beside its key. The settings objects are passed as void*: a block's fields all belong
// to the one struct its parent's access returns, which the table's construction pairs up.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace ascent::loader {

// A number of a block's settings struct, in SI. Integers (intervals) travel as doubles; optional
// members are absent until set.
struct NumberAccess {
  double (*get)(const void* block) = nullptr;
  void (*set)(void* block, double value) = nullptr;
  bool (*present)(const void* block) = nullptr;
};

// A block's settings inside its parent's: one (a plain or present optional member), none (an
// absent optional), or a list's items.
struct BlockAccess {
  std::size_t (*count)(const void* parent) = nullptr;
  void* (*item)(void* parent, std::size_t index) = nullptr;
  // A list item's id (stages and vehicle stages are named by it in paths); null: items are numbered.
  const std::string& (*id)(const void* item) = nullptr;
};

namespace access_detail {

template <class>
struct member_of;
template <class Block, class Value>
struct member_of<Value Block::*> {
  using block = Block;
  using value = Value;
};

template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};
template <class T>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<std::vector<T>> : std::true_type {};

template <class T, class = void>
struct has_id : std::false_type {};
template <class T>
struct has_id<T, std::void_t<decltype(std::declval<T>().id)>> : std::true_type {};

// A number member: arithmetic, or an optional arithmetic; anything else binds a block.
template <class T>
struct is_number : std::is_arithmetic<T> {};
template <class T>
struct is_number<std::optional<T>> : std::is_arithmetic<T> {};

template <auto Member>
constexpr bool binds_number() {
  return is_number<typename member_of<decltype(Member)>::value>::value;
}

}  // namespace access_detail

// The number at `Member` (double, int, or std::optional<double>).
template <auto Member>
NumberAccess number_member() {
  using Block = typename access_detail::member_of<decltype(Member)>::block;
  using Value = typename access_detail::member_of<decltype(Member)>::value;
  NumberAccess a;
  if constexpr (access_detail::is_optional<Value>::value) {
    a.get = [](const void* b) { return *(static_cast<const Block*>(b)->*Member); };
    a.set = [](void* b, double v) { static_cast<Block*>(b)->*Member = v; };
    a.present = [](const void* b) { return (static_cast<const Block*>(b)->*Member).has_value(); };
  } else {
    a.get = [](const void* b) { return static_cast<double>(static_cast<const Block*>(b)->*Member); };
    a.set = [](void* b, double v) { static_cast<Block*>(b)->*Member = static_cast<Value>(v); };
    a.present = [](const void*) { return true; };
  }
  return a;
}

// The block at `Member`: a struct, an optional struct, or a vector of structs.
template <auto Member>
BlockAccess block_member() {
  using Block = typename access_detail::member_of<decltype(Member)>::block;
  using Value = typename access_detail::member_of<decltype(Member)>::value;
  BlockAccess a;
  if constexpr (access_detail::is_optional<Value>::value) {
    a.count = [](const void* p) -> std::size_t { return (static_cast<const Block*>(p)->*Member).has_value() ? 1 : 0; };
    a.item = [](void* p, std::size_t) -> void* { return &*(static_cast<Block*>(p)->*Member); };
  } else if constexpr (access_detail::is_vector<Value>::value) {
    using Item = typename Value::value_type;
    a.count = [](const void* p) { return (static_cast<const Block*>(p)->*Member).size(); };
    a.item = [](void* p, std::size_t i) -> void* { return &(static_cast<Block*>(p)->*Member)[i]; };
    if constexpr (access_detail::has_id<Item>::value) {
      a.id = [](const void* item) -> const std::string& { return static_cast<const Item*>(item)->id; };
    }
  } else {
    a.count = [](const void*) -> std::size_t { return 1; };
    a.item = [](void* p, std::size_t) -> void* { return &(static_cast<Block*>(p)->*Member); };
  }
  return a;
}

}  // namespace ascent::loader
