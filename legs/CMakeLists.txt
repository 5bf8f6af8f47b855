# Leg models: kinematics, Jacobians and gravity torques of one leg.
actpoly_add_module(actpoly_legs legs
  src/callback_leg.cc
  src/hyq.cc
  src/leg_model.cc
  src/robot.cc
)
target_link_libraries(actpoly_legs PUBLIC actpoly::geometry)
