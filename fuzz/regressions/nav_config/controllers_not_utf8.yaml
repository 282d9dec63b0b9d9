{
 "controllers":: 0.ØØØØØØØØØØØØØØØØØØØØØØØØ5,
  "gamma": 0.95,
  "initial_q": 1.0
 },
 "local_radius": 2,
 "ph_reset": {
  "alpha_factor": 0.99,
  "alpha_floor": 0.1,
  "delta": 0.1,
  "epsilon_factor": 0.95,
  "epsilon_floor": 0.1,
  "initial_epsilon": 1.0,
  "lambda": 5.0
 }ƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒ,
 "planner": {
  "iterations": 20000,
 "fixed": {
  "epsilon": 0.1
 },
 "learner": {
  "alpha": 0.5,
  "gamma": 0.95,
  "initial_q": 1.0
 },
 "local_radius": 2,
 "ph_reset": {
  "alpha_fs": 0,eps": 10
 },
 "episodes": 0,
 "
  "time_limit": 1.0
 },
 "random": {
  "high": 0.5,
  "fixed": {
  "epsilon":l