#include "quadtune/optimizers/external_work.h"

namespace quadtune {
namespace {

thread_local ExternalWorkHost* current_host = nullptr;

}  // namespace

ExternalWorkHost* external_work_host() {
  return current_host;
}

ScopedExternalWorkHost::ScopedExternalWorkHost(ExternalWorkHost* host) : previous_(current_host) {
  current_host = host;
}

ScopedExternalWorkHost::~ScopedExternalWorkHost() {
  current_host = previous_;
}

}  // namespace quadtune
