# The multi-machine layout: the control system, the simulator and each vehicle in its own
# container, one ROS master, one network. Vehicles reach the scheduler's GoTo port over TCP.
#   docker compose -f docker/compose.yaml up --build
# control.launch, simulator.launch and vehicle.launch (warehouse_bringup) arrive with the
# scheduler, the ODE simulator and the vehicle nodes (issues 5, 7, 8); until then this file is the plan.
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
    command: ["roslaunch", "warehouse_bringup", "simulator.launch"]
    environment:
      ROS_MASTER_URI: http://master:11311
      ROS_HOSTNAME: simulator

  agv_1:     # one vehicle: goto_bridge + agv_controller, as on its own computer
    <<: *workspace
    depends_on: [control, simulator]
    command: ["roslaunch", "warehouse_bringup", "vehicle.launch", "vehicle:=agv_1", "goto_host:=control"]
    environment:
      ROS_MASTER_URI: http://master:11311
      ROS_HOSTNAME: agv_1

  agv_2:
    <<: *workspace
    depends_on: [control, simulator]
    command: ["roslaunch", "warehouse_bringup", "vehicle.launch", "vehicle:=agv_2", "goto_host:=control"]
    environment:
      ROS_MASTER_URI: http://master:11311
      ROS_HOSTNAME: agv_2

networks:
  warehouse: {}
