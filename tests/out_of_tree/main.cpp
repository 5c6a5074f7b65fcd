// An optimizer written outside quadtune: compass search (Kolda, Lewis & Torczon, "Optimization by
// direct search", SIAM Review 45(3), 2003, section 3). It polls x +- step e_i, moves to the first
// improving point, and halves the step when no poll point improves. It starts from a seeded
// uniform point of the box. Bounds: poll points are clamped into the box.

#include <algorithm>
#include <vector>

#include <quadtune/cli/cli.h>
#include <quadtune/optimizers/optimizer.h>

struct CompassSearchOptions {
  double initial_step = 0.25;  // fraction of the box width
  double min_step = 1e-9;

  template <class Visitor>
  void visit(Visitor& v) {
    v("initial_step", initial_step, "first poll step, as a fraction of the box width");
    v("min_step", min_step, "converged once the step is below this fraction");
  }
  std::string validate() const {
    if (!(initial_step > 0.0 && initial_step <= 1.0)) return "initial_step must lie in (0, 1]";
    if (!(min_step > 0.0 && min_step < initial_step))
      return "min_step must lie in (0, initial_step)";
    return "";
  }
};

class CompassSearch {
 public:
  static constexpr const char* kName = "compass";
  static constexpr const char* kDescription = "compass search (Kolda, Lewis & Torczon 2003)";
  using Options = CompassSearchOptions;

  explicit CompassSearch(const Options& options) : options_(options) {}
  const Options& options() const { return options_; }

  quadtune::Outcome run(quadtune::Context& context) const {
    std::vector<double> x(context.dimension());
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = context.random().uniform(context.lower()[i], context.upper()[i]);
    double f = context.evaluate(x);
    double step = options_.initial_step;
    while (step >= options_.min_step) {
      bool improved = false;
      for (std::size_t i = 0; i < x.size() && !improved; ++i) {
        for (double sign : {1.0, -1.0}) {
          std::vector<double> poll = x;
          const double width = context.upper()[i] - context.lower()[i];
          poll[i] = std::clamp(x[i] + sign * step * width, context.lower()[i], context.upper()[i]);
          const double fp = context.evaluate(poll);
          if (fp < f) {
            x = poll;
            f = fp;
            improved = true;
            break;
          }
        }
      }
      if (!improved) step *= 0.5;
      context.end_generation();
    }
    return {quadtune::Termination::kConverged, "step below min_step"};
  }

 private:
  Options options_;
};

int main(int argc, char** argv) {
  quadtune::OptimizerRegistry registry = quadtune::builtin_optimizers();
  registry.add<CompassSearch>();
  return quadtune::run_cli(argc, argv, registry);
}
