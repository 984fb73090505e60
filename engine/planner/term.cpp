// Interning symbols and constants, and comparing values under a condition's operator.
#include "aip/planner/term.hpp"

#include <fmt/format.h>

namespace aip::planner {

Symbol SymbolTable::intern(std::string_view name) {
  auto [it, fresh] = ids_.try_emplace(std::string(name), static_cast<Symbol>(names_.size()));
  if (fresh) names_.emplace_back(name);
  return it->second;
}

namespace {

std::string key_of(const model::Value& v) {
  if (v.kind == model::Value::Kind::object) return fmt::format("o{}", static_cast<const void*>(v.object));
  // Quantities by their SI value and dimension, so 1000 mm and 1 m are one constant.
  if (v.kind == model::Value::Kind::quantity) {
    return fmt::format("q{}:{}", static_cast<int>(v.quantity.dimension), v.quantity.si);
  }
  return fmt::format("{}:{}", static_cast<int>(v.kind), model::to_string(v));
}

}  // namespace

ConstId ConstantPool::intern(const model::Value& v) {
  auto [it, fresh] = ids_.try_emplace(key_of(v), static_cast<ConstId>(values_.size()));
  if (fresh) {
    values_.push_back(v);
    values_.back().where = {};
  }
  return it->second;
}

ConstId ConstantPool::object(const model::Instance* inst) {
  model::Value v;
  v.kind = model::Value::Kind::object;
  v.object = inst;
  return intern(v);
}

ConstId ConstantPool::boolean(bool b) {
  model::Value v;
  v.kind = model::Value::Kind::boolean;
  v.boolean = b;
  return intern(v);
}

ConstId ConstantPool::nil() {
  model::Value v;
  v.kind = model::Value::Kind::nil;
  return intern(v);
}

bool satisfies(const model::Value& have, Op op, const model::Value& want) {
  using K = model::Value::Kind;
  if (have.kind == K::unknown || want.kind == K::unknown) return false;  // unknown proves nothing
  if (op == Op::eq) return have == want;
  if (op == Op::ne) return !(have == want);
  if (have.kind != K::quantity || want.kind != K::quantity) return false;
  if (have.quantity.dimension != want.quantity.dimension) return false;
  const double a = have.quantity.si, b = want.quantity.si;
  switch (op) {
    case Op::lt: return a < b;
    case Op::le: return a <= b;
    case Op::gt: return a > b;
    case Op::ge: return a >= b;
    default: return false;
  }
}

bool satisfies(const ConstantPool& pool, ConstId have, Op op, ConstId want) {
  if (have == want) return op == Op::eq || op == Op::le || op == Op::ge;
  return satisfies(pool.value(have), op, pool.value(want));
}

}  // namespace aip::planner
