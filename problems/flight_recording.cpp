#include "quadtune/problems/flight_recording.h"

#include "quadtune/problems/quadrotor_simulation.h"

namespace quadtune {

namespace {

template <class References>
SimulationResult<double> record_flight(const ModelSettings& settings, const References& table,
                                       const LoopGains<double>& gains,
                                       const FlightSampleSink& sink) {
  FlightSample sample;
  return simulate_flight(
      settings, table, gains,
      [&](long n, double t, const auto& y, const auto& node, const FilteredReference& ref) {
        sample.t = t;
        for (int i = 0; i < kPlantStateSize; ++i) sample.state[i] = y[i];
        sample.raw = table.raw_at_node(n);
        for (int c = 0; c < kReferenceChannels; ++c) sample.filtered[c] = ref.value[c];
        sample.phi_command = node.control.phi_command;
        sample.theta_command = node.control.theta_command;
        sample.body = node.body;
        sample.rotor_speeds = node.speeds;
        sample.wind = node.wind;
        sample.measured = node.measured;
        sink(sample);
      });
}

}  // namespace

SimulationResult<double> simulate_recorded(const ModelSettings& settings,
                                           const ReferenceTable& table,
                                           const LoopGains<double>& gains,
                                           const FlightSampleSink& sink) {
  return record_flight(settings, table, gains, sink);
}

SimulationResult<double> simulate_recorded(const ModelSettings& settings,
                                           const ReferenceStream& stream,
                                           const LoopGains<double>& gains,
                                           const FlightSampleSink& sink) {
  return record_flight(settings, stream, gains, sink);
}

}  // namespace quadtune
