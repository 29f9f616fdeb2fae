// Writes a translation unit: the product kernels of a compile-time probe
// (bench/compile_time_tus/every_product.cpp, or the products part of
// every_operation_every_type.cpp with `interior`) written out as plain C++ functions, one per
// kernel, on plain structs of doubles, with the same harness (each result's stored coefficients
// summed). It is the "hand-written" twin of the probe: the same arithmetic with no header and
// no templates, so bench/compile_time can show what the compile-time algebra costs over plain
// code, and what plain code alone costs on this machine.
//
// The formulas come from running the rga operations on rga::symbolic values (so they are the
// ones rga computes, term for term); a kernel is emitted for every (operation, operand types),
// zero results included, as the probe instantiates them.
//   plain_kernels [interior] [output file; default stdout]
// tests/test_plain_twin.cpp checks the twin of every_product.cpp against it on exact inputs.
#include <rga/rga.hpp>
#include <rga/symbolic.hpp>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>

namespace {
using S = rga::symbolic;
using named = std::tuple<rga::point<S>, rga::line<S>, rga::plane<S>, rga::motor<S>, rga::flector<S>, rga::magnitude<S>>;
constexpr const char* type_names[] = {"point", "line", "plane", "motor", "flector", "magnitude"};

std::ostream* out = &std::cout;
std::string body;  // the functions, in order
int kernel_count = 0;

// A struct with the named type's members, in declaration order.
template <class X>
void declare(const char* name) {
  using D = rga::named_description<X>;
  *out << "struct " << name << " {";
  for (std::size_t k = 0; k < D::names.size(); ++k) *out << (k == 0 ? " double " : ", ") << D::names[k];
  *out << "; };\n";
}

// One kernel: a function returning a struct of the result's stored coefficients, and the
// harness line that sums them.
template <class R>
void emit(const R& result, const std::string& params, const std::string& args, std::string& harness) {
  constexpr std::size_t n = rga::shape_size(rga::shape_of<R>);
  const std::string f = "k" + std::to_string(kernel_count++);
  if constexpr (n == 0) {  // an identically zero product: called, nothing read or summed (as in the probe)
    std::string unused;
    for (const char* v : {"a", "b"})
      if (args.find(v) != std::string::npos) unused += std::string(" (void)") + v + ";";
    body += "static inline c0 " + f + "(" + params + ") {" + unused + " return {}; }\n";
    harness += "  (void)" + f + "(" + args + ");\n";
    return;
  }
  // every stored coefficient is assigned (no zero-initialization first, as in rga's kernels)
  std::string text = "static inline c" + std::to_string(n) + " " + f + "(" + params + ") { c" + std::to_string(n) + " r;";
  [&]<std::size_t... K>(std::index_sequence<K...>) {
    ((text += " r.v[" + std::to_string(K) + "] = " + rga::formula(rga::get_slot<K>(result)) + ";"), ...);
  }(std::make_index_sequence<n>{});
  text += " return r; }\n";
  if (text.find('^') != std::string::npos || text.find('/') != std::string::npos) {
    std::cerr << "plain_kernels: a formula has a power or a fraction, which plain C++ would misread: " << text;
    std::exit(1);
  }
  body += text;
  harness += "  { const c" + std::to_string(n) + " r = " + f + "(" + args + ");";
  for (std::size_t k = 0; k < n; ++k) harness += " s += r.v[" + std::to_string(k) + "];";
  harness += " }\n";
}

template <std::size_t IA, std::size_t IB>
void binary(bool interior) {
  using A = std::tuple_element_t<IA, named>;
  using B = std::tuple_element_t<IB, named>;
  const A a = rga::symbolic_value<A>("a");
  const B b = rga::symbolic_value<B>("b");
  const std::string params = std::string("const ") + type_names[IA] + "& a, const " + type_names[IB] + "& b";
  std::string h;
  emit(rga::wedge(a, b), params, "a, b", h);
  emit(rga::antiwedge(a, b), params, "a, b", h);
  emit(rga::geometric_product(a, b), params, "a, b", h);
  emit(rga::geometric_antiproduct(a, b), params, "a, b", h);
  emit(rga::dot(a, b), params, "a, b", h);
  emit(rga::antidot(a, b), params, "a, b", h);
  if (interior) {
    emit(rga::bulk_contraction(a, b), params, "a, b", h);
    emit(rga::weight_contraction(a, b), params, "a, b", h);
    emit(rga::bulk_expansion(a, b), params, "a, b", h);
    emit(rga::weight_expansion(a, b), params, "a, b", h);
  }
  body += "double products_" + std::to_string(IA) + "_" + std::to_string(IB) + "(" + params + ") {\n  double s = 0;\n" + h +
          "  return s;\n}\n";
}

template <std::size_t IA>
void unary() {
  using A = std::tuple_element_t<IA, named>;
  const A a = rga::symbolic_value<A>("a");
  const std::string params = std::string("const ") + type_names[IA] + "& a";
  std::string h;
  emit(rga::right_complement(a), params, "a", h);
  emit(rga::left_complement(a), params, "a", h);
  emit(rga::reverse(a), params, "a", h);
  emit(rga::antireverse(a), params, "a", h);
  emit(rga::bulk(a), params, "a", h);
  emit(rga::weight(a), params, "a", h);
  emit(rga::bulk_dual(a), params, "a", h);
  emit(rga::weight_dual(a), params, "a", h);
  emit(rga::left_bulk_dual(a), params, "a", h);
  emit(rga::left_weight_dual(a), params, "a", h);
  emit(rga::attitude(a), params, "a", h);
  body += "double maps_" + std::to_string(IA) + "(" + params + ") {\n  double s = 0;\n" + h + "  return s;\n}\n";
}
}  // namespace

int main(int argc, char** argv) {
  bool interior = false;
  std::ofstream file;
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]) == "interior") {
      interior = true;
    } else {
      file.open(argv[i]);
      if (!file) {
        std::cerr << "plain_kernels: cannot write " << argv[i] << "\n";
        return 1;
      }
      out = &file;
    }
  }
  *out << "// Generated by bench/plain_kernels" << (interior ? " interior" : "")
            << ": rga's product kernels as plain C++ (see that file).\n";
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (declare<std::tuple_element_t<I, named>>(type_names[I]), ...);
    for (std::size_t n = 0; n <= 16; ++n)
      *out << "struct c" << n << " { double v[" << (n == 0 ? 1 : n) << "]; };\n";
    *out << "namespace {\n";
    (unary<I>(), ...);
    auto row = [&]<std::size_t IA>(std::integral_constant<std::size_t, IA>) { (binary<IA, I>(interior), ...); };
    (row(std::integral_constant<std::size_t, I>{}), ...);
    *out << body << "}  // namespace\n";
    *out << "double every_product(const point& p, const line& l, const plane& g, const motor& m, const flector& f, "
                 "const magnitude& x) {\n  double s = 0;\n";
    const char* arg[] = {"p", "l", "g", "m", "f", "x"};
    for (std::size_t a = 0; a < sizeof...(I); ++a) {
      *out << "  s += maps_" << a << "(" << arg[a] << ");\n";
      for (std::size_t b = 0; b < sizeof...(I); ++b)
        *out << "  s += products_" << a << "_" << b << "(" << arg[a] << ", " << arg[b] << ");\n";
    }
    *out << "  return s;\n}\n";
  }(std::make_index_sequence<std::tuple_size_v<named>>{});
  std::cerr << "plain_kernels: " << kernel_count << " kernels\n";
}
