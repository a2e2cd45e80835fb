// The CLI's use of the one training loop (core::TrainingLoop): progress lines as it runs.
#pragma once

#include "progress_reporter.h"

#include "infosearch/core/environment.h"
#include "infosearch/core/learner.h"
#include "infosearch/core/session.h"
#include "infosearch/core/training_loop.h"

namespace infosearch::app {

core::TrainingResult runTraining(core::Session& session, core::Learner& learner, core::Environment& environment,
                                 ProgressReporter& progress, int threads);

}  // namespace infosearch::app
