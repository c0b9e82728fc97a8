# The experiment harness: simulation core, and (in its own issue) maps, verification and
# reports. It runs the stack's controller; it never carries a copy of it.
add_subdirectory(sim)
add_subdirectory(verify)
add_subdirectory(scenario)
add_subdirectory(run)
add_subdirectory(app)
add_subdirectory(demo)
