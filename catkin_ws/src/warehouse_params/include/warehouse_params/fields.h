#pragma once
/// How a params struct lists its fields once: next to the struct,
///
///   template <typename P, typename Visit, warehouse_params::IsParams<P, MyParams> = 0>
///   void visitFields(P& p, Visit&& visit) { visit("speed", p.speed); visit("seed", p.seed); ... }
///
/// visit(name, field) per field, named as in the node's parameters and config yaml, for a MyParams and a
/// const MyParams alike. The loader (strict_reader.h), the yaml test (config_check.h) and flat files
/// (flat_yaml.h) all go through it. ROS-free.
#include <type_traits>

namespace warehouse_params
{
/// Picks the visitFields of Struct (const or not) among those of one namespace.
template <typename P, typename Struct>
using IsParams = std::enable_if_t<std::is_same_v<std::remove_const_t<P>, Struct>, int>;

}  // namespace warehouse_params
