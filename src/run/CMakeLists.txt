# SPDX-License-Identifier: MIT
target_sources(chutewear PRIVATE case_runner.cpp particle_sources.cpp chute_coupling.cpp chute_answer.cpp liner_life.cpp
                                 run_summary.cpp
                                 wear_rate_fit.cpp steady_wear_check.cpp decomposed_run.cpp
                                 decomposed_checkpoint.cpp)
