# SITL overrides of src/pad_estimator/config/pad_estimator.yaml (only values that differ).
# A pad that turns (fast.yaml: 1.5 m/s on a 10 m circle): estimate its acceleration, so
# that the 0.37 s old detections are predicted along the curve (the constant-velocity
# model missed ~3 cm). The simulator's detections are millimetre-accurate, which is why
# the velocity noise can be this low.
pad_accel_std: 0.2
pad_accel_tau: 5.0
accel_noise: 0.05
# The pad rides on a vehicle whose velocity turns with its heading: estimate the heading
# from the tag and its rate, so a turn's acceleration is known as soon as the turn is.
# 0.3 rad/s is a car at 1.5 m/s on a 5 m radius, a brisk turn for a vehicle carrying a pad;
# a turn is held for tens of seconds (20 s), and its rate may then change by
# sqrt(2 std^2 / tau) = 0.09 rad/s in a second (steering into or out of a turn). Shorter
# taus make the rate follow the heading noise (gtest
# MeasuredHeadingGivesTheTurnsAccelerationWithoutTheSingerLag: 0.01 rad headings).
pad_yaw_rate_std: 0.3
pad_yaw_rate_tau: 20.0
# Pads that drive straight or stand, and pads that sway: the Singer noise that follows a
# sway lets the acceleration of a straight pad wander by a few cm/s^2, which a blind final
# descent extrapolates (random_055 of seed 1: 16 cm in 2.4 s). So a steady model (no
# acceleration but the turn) runs beside it, and the IMM mixes them. A pad keeps to its
# kind of motion for a while: a ship's sway or a car's straight run lasts tens of seconds,
# longer than the ~1 s the filter needs to tell them apart; 10 s is the mean sojourn.
maneuver_switch: 10.0
# Pads that sway (a deck rolling, a cart weaving): the Singer state trails a sway's
# acceleration by about a second (random_056 of seed 1, 1.14 m every 5.86 s, was held), and
# over the 0.4 s latency that lag becomes a position error (tag_servo_bench's sway stream).
# A bank of sway models, each a lightly damped oscillator of one period, holds the sinusoid
# itself. The periods cover what eval-random draws and what decks do (4-20 s). The IMM can
# tell the periods apart only when each model is too stiff to follow a sway of another
# period: a damping of 0.05 lets a sway's amplitude and phase wander over 1 / (zeta w), about
# three periods, and a std of 0.5 m/s^2 is a 0.8 m sway every 8 s. So stiff, a model holds
# a sway of a period within about 10 % of its own, and nine models spaced by a factor
# 5^(1/8) = 1.22 leave no period further than 11 % from one. (Five models of std 1 m/s^2
# and damping 0.1 followed a 5.86 s sway with the 8.9 s model: 3.17 cm at 0.41 s latency in
# the bench's sway stream, where this bank gives 1.93 cm.) The periods, std and damping
# are the package defaults (config/pad_estimator.yaml); only the bank is switched on here.
sway_models: 9
rangefinder_std: 0.01     # the simulator's range noise (landing_sim scenario rangefinder_std)
