# Simulation layer (scenes, controller, contact, logging, rendering) and the thin tools.
add_subdirectory(tools)
