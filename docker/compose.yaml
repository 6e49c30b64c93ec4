# The multi-machine layout: the control system, the simulator and each vehicle in its own
# container, one ROS master, one network. Vehicles reach the scheduler's GoTo port over TCP.
#   docker compose -f docker/compose.yaml up --build
# The simulator and vehicle services use the launch files that exist (ode_simulator.launch,
# agv_controller's vehicle.launch); warehouse_bringup's control.launch (the control side of
# warehouse.launch on its own, GoTo server on 0.0.0.0) does not exist yet: on one machine,
# warehouse.launch runs everything.
x-workspace: &workspace
  build:
    context: ..
    dockerfile: docker/Dockerfile
  image: warehouse
  entrypoint: ["/warehouse/docker/entrypoint.sh"]
  environment:
    ROS_MASTER_URI: http://master:11311
  networks: [warehouse]

services:
  master:
    <<: *workspace
    command: ["roscore"]
    environment:
      ROS_HOSTNAME: master

  control:   # map_processing, mission_planner, task_scheduler (GoTo server), warehouse_status
    <<: *workspace
    depends_on: [master]
    command: ["roslaunch", "warehouse_bringup", "control.launch", "goto_address:=0.0.0.0"]
    environment:
      ROS_MASTER_URI: http://master:11311
      ROS_HOSTNAME: control

  simulator: # ode_simulator: the physics world
    <<: *workspace
    depends_on: [master]
    command: ["roslaunch", "ode_simulator", "ode_simulator.launch", "real_time_factor:=1", "laser:=false",
              "wait_for_controllers:=true", "max_control_lag_s:=0.1", "clock_rate_hz:=50", "pallet_size_m:=0.6"]
    environment:
      ROS_MASTER_URI: http://master:11311
      ROS_HOSTNAME: simulator

  agv_1:     # one vehicle: goto_bridge + agv_controller, as on its own computer
    <<: *workspace
    depends_on: [control, simulator]
    command: ["roslaunch", "agv_controller", "vehicle.launch", "vehicle:=agv_1", "host:=control"]
    environment:
      ROS_MASTER_URI: http://master:11311
      ROS_HOSTNAME: agv_1

  agv_2:
    <<: *workspace
    depends_on: [control, simulator]
    command: ["roslaunch", "agv_controller", "vehicle.launch", "vehicle:=agv_2", "host:=control"]
    environment:
      ROS_MASTER_URI: http://master:11311
      ROS_HOSTNAME: agv_2

networks:
  warehouse: {}
