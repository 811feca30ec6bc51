// Nanoseconds per call of vdt's orient2d / incircle against CGAL's Epick
// predicates, on 10^6 random points and on sets that defeat the
// floating-point filter (nearly degenerate and exactly degenerate inputs).
// Prints a table; asserts nothing.
#include "core/exact/predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kPoints = 1'000'000;
constexpr int kRepeats = 5;

struct PointSet {
  std::string name;
  std::vector<glm::dvec2> ours;
  std::vector<Kernel::Point_2> cgal;
};

PointSet make_set(std::string name, std::vector<glm::dvec2> points) {
  PointSet set{std::move(name), std::move(points), {}};
  set.cgal.reserve(set.ours.size());
  for (const glm::dvec2& p : set.ours) {
    set.cgal.emplace_back(p.x, p.y);
  }
  return set;
}

// Uniform in the unit square: the filter decides almost every call.
PointSet random_set(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<glm::dvec2> points(kPoints);
  for (auto& p : points) {
    p = {u(rng), u(rng)};
  }
  return make_set("random", std::move(points));
}

// Rounded points of one line (orient2d) or one circle (incircle): every
// consecutive triple / quadruple is degenerate up to rounding, so the filter
// fails and the exact stage runs on (generally inexact) coordinate differences.
PointSet near_line_set(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const glm::dvec2 a(0.1, 0.3), b(0.7, 0.9);
  std::vector<glm::dvec2> points(kPoints);
  for (auto& p : points) {
    p = a + u(rng) * (b - a);
  }
  return make_set("near-collinear", std::move(points));
}

PointSet near_circle_set(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 2.0 * std::numbers::pi);
  std::vector<glm::dvec2> points(kPoints);
  for (auto& p : points) {
    const double t = u(rng);
    p = glm::dvec2(0.3, 0.2) + 0.7 * glm::dvec2(std::cos(t), std::sin(t));
  }
  return make_set("near-cocircular", std::move(points));
}

// Lattice points of the circle x^2 + y^2 = 65^2 (shifted), drawn at random:
// every quadruple is exactly cocircular, so every incircle call is an exact
// zero, with exact coordinate differences.
PointSet lattice_circle_set(std::mt19937_64& rng) {
  std::vector<glm::dvec2> circle;
  for (int x = -65; x <= 65; ++x) {
    for (int y = -65; y <= 65; ++y) {
      if (x * x + y * y == 65 * 65) {
        circle.emplace_back(x + 1000, y - 300);
      }
    }
  }
  std::uniform_int_distribution<std::size_t> pick(0, circle.size() - 1);
  std::vector<glm::dvec2> points(kPoints);
  for (auto& p : points) {
    p = circle[pick(rng)];
  }
  return make_set("lattice-cocircular", std::move(points));
}

// Integer points of one line: exactly collinear triples, for orient2d.
PointSet lattice_line_set(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> t(-100000, 100000);
  std::vector<glm::dvec2> points(kPoints);
  for (auto& p : points) {
    const double s = t(rng);
    p = {3.0 * s + 7.0, -2.0 * s + 5.0};
  }
  return make_set("lattice-collinear", std::move(points));
}

// Best of kRepeats runs of `body`, in nanoseconds per call.
double time_per_call(const std::function<long()>& body, long& checksum) {
  double best = 1e300;
  for (int r = 0; r < kRepeats; ++r) {
    const auto start = Clock::now();
    checksum += body();
    const auto stop = Clock::now();
    best = std::min(best, std::chrono::duration<double, std::nano>(stop - start).count());
  }
  return best / static_cast<double>(kPoints);
}

struct Row {
  std::string predicate, input;
  double ours_ns, cgal_ns;
  std::size_t disagreements;
};

Row bench_orient2d(const PointSet& set, long& checksum) {
  const std::size_t n = set.ours.size();
  const auto& p = set.ours;
  const auto& q = set.cgal;
  const double ours = time_per_call(
      [&] {
        long sum = 0;
        for (std::size_t i = 0; i < n; ++i) {
          sum += vdt::predicates::orient2d(p[i], p[(i + 1) % n], p[(i + 2) % n]);
        }
        return sum;
      },
      checksum);
  const double cgal = time_per_call(
      [&] {
        long sum = 0;
        for (std::size_t i = 0; i < n; ++i) {
          sum += static_cast<int>(CGAL::orientation(q[i], q[(i + 1) % n], q[(i + 2) % n]));
        }
        return sum;
      },
      checksum);
  std::size_t disagreements = 0;
  for (std::size_t i = 0; i < n; ++i) {
    disagreements += vdt::predicates::orient2d(p[i], p[(i + 1) % n], p[(i + 2) % n]) !=
                     static_cast<int>(CGAL::orientation(q[i], q[(i + 1) % n], q[(i + 2) % n]));
  }
  return {"orient2d", set.name, ours, cgal, disagreements};
}

Row bench_incircle(const PointSet& set, long& checksum) {
  const std::size_t n = set.ours.size();
  const auto& p = set.ours;
  const auto& q = set.cgal;
  const double ours = time_per_call(
      [&] {
        long sum = 0;
        for (std::size_t i = 0; i < n; ++i) {
          sum += vdt::predicates::incircle(p[i], p[(i + 1) % n], p[(i + 2) % n], p[(i + 3) % n]);
        }
        return sum;
      },
      checksum);
  const double cgal = time_per_call(
      [&] {
        long sum = 0;
        for (std::size_t i = 0; i < n; ++i) {
          sum += static_cast<int>(
              CGAL::side_of_oriented_circle(q[i], q[(i + 1) % n], q[(i + 2) % n], q[(i + 3) % n]));
        }
        return sum;
      },
      checksum);
  std::size_t disagreements = 0;
  for (std::size_t i = 0; i < n; ++i) {
    disagreements +=
        vdt::predicates::incircle(p[i], p[(i + 1) % n], p[(i + 2) % n], p[(i + 3) % n]) !=
        static_cast<int>(CGAL::side_of_oriented_circle(q[i], q[(i + 1) % n], q[(i + 2) % n], q[(i + 3) % n]));
  }
  return {"incircle", set.name, ours, cgal, disagreements};
}

} // namespace

int main() {
  std::mt19937_64 rng(20240601);
  const PointSet random = random_set(rng);
  const PointSet near_line = near_line_set(rng);
  const PointSet lattice_line = lattice_line_set(rng);
  const PointSet near_circle = near_circle_set(rng);
  const PointSet lattice_circle = lattice_circle_set(rng);

  long checksum = 0;
  std::vector<Row> rows;
  rows.push_back(bench_orient2d(random, checksum));
  rows.push_back(bench_orient2d(near_line, checksum));
  rows.push_back(bench_orient2d(lattice_line, checksum));
  rows.push_back(bench_incircle(random, checksum));
  rows.push_back(bench_incircle(near_circle, checksum));
  rows.push_back(bench_incircle(lattice_circle, checksum));

  std::printf("%zu calls per row, best of %d runs\n\n", kPoints, kRepeats);
  std::printf("%-10s %-20s %14s %14s %8s %14s\n", "predicate", "input", "vdt ns/call", "CGAL ns/call",
              "ratio", "disagreements");
  for (const Row& row : rows) {
    std::printf("%-10s %-20s %14.1f %14.1f %8.2f %14zu\n", row.predicate.c_str(), row.input.c_str(),
                row.ours_ns, row.cgal_ns, row.ours_ns / row.cgal_ns, row.disagreements);
  }
  std::printf("\n(checksum %ld)\n", checksum);
  return 0;
}
