#pragma once

// All of libdoe's statistical tests in one include (each header can also be used alone).
#include "repose/doe/outliers.h"
#include "repose/doe/stats_describe.h"
#include "repose/doe/stats_distributions.h"
#include "repose/doe/stats_kolmogorov_smirnov.h"
#include "repose/doe/stats_normality.h"
#include "repose/doe/stats_oneway_anova.h"
#include "repose/doe/stats_student_t.h"
#include "repose/doe/stats_variance_ratio.h"
