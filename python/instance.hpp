#pragma once
// The C++ object behind a Python instance of a bound class, refused when it was never built.
// `World.__new__(World)` makes an instance without running __init__; pybind11 then hands a
// method raw, unconstructed memory for `self` (it allocates the value lazily), so every method
// of a class Python may make that way takes `self` as an object and asks here first.

#include <pybind11/pybind11.h>

#include <string>

namespace swarmbuild::python {

/// The `T` that `self` holds. TypeError when `self` is not a `T` (an unbound method called on
/// another object) or was made by `T.__new__` without __init__; `name` is the class's Python name.
template <class T>
[[nodiscard]] T& initialised(pybind11::handle self, const char* name) {
  if (!pybind11::isinstance<T>(self))
    throw pybind11::type_error(std::string(name) + ": expected a " + name + ", not " +
                               pybind11::str(pybind11::type::of(self).attr("__name__")).cast<std::string>());
  auto* inst = reinterpret_cast<pybind11::detail::instance*>(self.ptr());
  const pybind11::detail::value_and_holder v =
      inst->get_value_and_holder(pybind11::detail::get_type_info(typeid(T)), false);
  if (v.inst == nullptr || !v || !v.holder_constructed())
    throw pybind11::type_error(std::string(name) + ": not initialised (made by " + name + ".__new__ without __init__)");
  return *v.value_ptr<T>();
}

}  // namespace swarmbuild::python
