# Robot implementations behind core/agent's interface: scenario files, the simulated ERS-7, real sources.
add_subdirectory(scenario)
add_subdirectory(sim)
add_subdirectory(sources)
add_subdirectory(training)
