# The experiment harness: simulation models, verification with FCL, scenarios, the run
# loop, the paper's observations and the formation-harness command. It runs the stack's controller; it never
# carries a copy of it.
add_subdirectory(sim)
add_subdirectory(verify)
add_subdirectory(scenario)
add_subdirectory(run)
add_subdirectory(observe)
add_subdirectory(suite)
add_subdirectory(app)
