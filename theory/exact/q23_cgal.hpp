// grainproof::exact::Q23 as a CGAL number type (a FieldNumberType that is RealEmbeddable and exact), so that
// CGAL::Simple_cartesian<Q23> evaluates every predicate of CGAL::Delaunay_triangulation_3 exactly in
// Q(sqrt2, sqrt3) -- the degenerate cases of the HCP (six co-spherical points of an octahedral hole) are
// then decided by CGAL's symbolic perturbation, never by round-off.
//
// Include this only in translation units that use CGAL (theory/hcp/space_cells_cgal.cpp and its test).
#pragma once

#include <CGAL/Algebraic_structure_traits.h>
#include <CGAL/Real_embeddable_traits.h>
#include <CGAL/number_utils.h>

#include <utility>

#include "theory/exact/q23.hpp"

namespace CGAL {

// A field with exact arithmetic; no Sqrt functor: a square root need not lie in Q(sqrt2, sqrt3).
template <>
class Algebraic_structure_traits<grainproof::exact::Q23> : public Algebraic_structure_traits_base<grainproof::exact::Q23, Field_tag> {
 public:
  using Type = grainproof::exact::Q23;
  using Algebraic_category = Field_tag;
  using Is_exact = Tag_true;
  using Is_numerical_sensitive = Tag_false;

  struct Is_zero : public CGAL::cpp98::unary_function<Type, bool> {
    bool operator()(const Type& x) const { return x.is_zero(); }
  };
  struct Is_one : public CGAL::cpp98::unary_function<Type, bool> {
    bool operator()(const Type& x) const { return x == Type(1); }
  };
  struct Square : public CGAL::cpp98::unary_function<Type, Type> {
    Type operator()(const Type& x) const { return x * x; }
  };
  // In a field every non-zero element is a unit; CGAL's convention for fields: unit_part(0) = 1.
  struct Unit_part : public CGAL::cpp98::unary_function<Type, Type> {
    Type operator()(const Type& x) const { return x.is_zero() ? Type(1) : x; }
  };
  struct Integral_division : public CGAL::cpp98::binary_function<Type, Type, Type> {
    Type operator()(const Type& x, const Type& y) const { return x / y; }
  };
  struct Inverse : public CGAL::cpp98::unary_function<Type, Type> {
    Type operator()(const Type& x) const { return x.inverse(); }
  };
};

template <>
class Real_embeddable_traits<grainproof::exact::Q23>
    : public INTERN_RET::Real_embeddable_traits_base<grainproof::exact::Q23, CGAL::Tag_true> {
 public:
  using Type = grainproof::exact::Q23;

  struct Is_zero : public CGAL::cpp98::unary_function<Type, bool> {
    bool operator()(const Type& x) const { return x.is_zero(); }
  };
  struct Is_finite : public CGAL::cpp98::unary_function<Type, bool> {
    bool operator()(const Type&) const { return true; }
  };
  struct Is_positive : public CGAL::cpp98::unary_function<Type, bool> {
    bool operator()(const Type& x) const { return x.sign() > 0; }
  };
  struct Is_negative : public CGAL::cpp98::unary_function<Type, bool> {
    bool operator()(const Type& x) const { return x.sign() < 0; }
  };
  struct Abs : public CGAL::cpp98::unary_function<Type, Type> {
    Type operator()(const Type& x) const { return grainproof::exact::abs(x); }
  };
  struct Sgn : public CGAL::cpp98::unary_function<Type, ::CGAL::Sign> {
    ::CGAL::Sign operator()(const Type& x) const { return static_cast<::CGAL::Sign>(x.sign()); }
  };
  struct Compare : public CGAL::cpp98::binary_function<Type, Type, Comparison_result> {
    Comparison_result operator()(const Type& x, const Type& y) const { return static_cast<Comparison_result>((x - y).sign()); }
  };
  struct To_double : public CGAL::cpp98::unary_function<Type, double> {
    double operator()(const Type& x) const { return x.to_double(); }
  };
  // Q23::to_interval is guaranteed to contain the value (what CGAL's filters rely on).
  struct To_interval : public CGAL::cpp98::unary_function<Type, std::pair<double, double>> {
    std::pair<double, double> operator()(const Type& x) const { return x.to_interval(); }
  };
};

}  // namespace CGAL
