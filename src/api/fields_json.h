// The JSON of a struct from its one field list (Fields: visit(name, member, help)): every field
// in the list's order under its name, a member with a list of its own as an object, a vector of
// them as an array, anything else as nlohmann::json writes it.
#pragma once

#include <nlohmann/json.hpp>

#include <type_traits>
#include <utility>
#include <vector>

namespace qtree::api {

namespace fields_detail {

// Accepts any field: only there to ask whether a type has a list.
struct AnyField {
  template <class M>
  void operator()(const char*, M, const char*) {}
};

template <class T, class = void>
struct HasFields : std::false_type {};
template <class T>
struct HasFields<T, std::void_t<decltype(T::Fields(std::declval<AnyField&>()))>> : std::true_type {};

template <class T>
struct IsListOfFields : std::false_type {};
template <class T, class A>
struct IsListOfFields<std::vector<T, A>> : HasFields<T> {};

}  // namespace fields_detail

template <class T>
nlohmann::ordered_json FieldsJson(const T& value);

// One member's value as JSON.
template <class T>
nlohmann::ordered_json FieldValueJson(const T& value) {
  if constexpr (fields_detail::HasFields<T>::value) {
    return FieldsJson(value);
  } else if constexpr (fields_detail::IsListOfFields<T>::value) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const auto& x : value) out.push_back(FieldsJson(x));
    return out;
  } else {
    return nlohmann::ordered_json(value);
  }
}

template <class T>
nlohmann::ordered_json FieldsJson(const T& value) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  auto visit = [&](const char* name, auto member, const char*) { out[name] = FieldValueJson(value.*member); };
  T::Fields(visit);
  return out;
}

}  // namespace qtree::api
