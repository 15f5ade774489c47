# The only place where the SPH target and the rigid solver meet.
add_library(grit_coupling STATIC
  contact_model.cpp
  particle_contact.cpp
  stability_monitor.cpp
  surface_distance.cpp
  world.cpp)
target_link_libraries(grit_coupling PUBLIC grit_sph grit_rigid grit_options)
