# Leg models: kinematics, Jacobians and gravity torques of one leg.
find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)

actpoly_add_module(actpoly_legs legs
  src/callback_leg.cc
  src/hyq.cc
  src/leg_model.cc
  src/robot.cc
  src/torque_speed.cc
  src/urdf_leg.cc
)
target_link_libraries(actpoly_legs PUBLIC actpoly::geometry)
target_include_directories(actpoly_legs SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(actpoly_legs PRIVATE ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES} NLopt::nlopt)
