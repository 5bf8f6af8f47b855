# Leg models: kinematics, Jacobians and gravity torques of one leg.
add_library(actpoly_legs
  src/callback_leg.cc
  src/hyq.cc
  src/leg_model.cc
  src/robot.cc
)
add_library(actpoly::legs ALIAS actpoly_legs)
target_include_directories(actpoly_legs PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(actpoly_legs PUBLIC actpoly::geometry)
actpoly_target_warnings(actpoly_legs)
