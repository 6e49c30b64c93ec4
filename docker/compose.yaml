# The multi-machine layout: a ROS master, the control system, the simulator and each vehicle in its
# own container, on one network. The vehicles reach the scheduler's GoTo port over TCP, authenticated
# (GoTo protocol version 2) with keys from one fleet key.
#   docker compose -f docker/compose.yaml up --build --abort-on-container-exit
# control: warehouse_bringup's control.launch (the control side of warehouse.launch: map_processing,
# mission_planner, task_scheduler with its GoTo server on 0.0.0.0, warehouse_status, which ends it at
# completion); simulator: ode_simulator.launch; agv_N: vehicle_bringup's vehicle.launch (goto_bridge
# and agv_controller), as on the vehicle's own computer. One vehicle per dock of vmac2011: the
# simulator starts time once all four controllers listen.
# keys makes the fleet key and each vehicle's own key (goto_key derive) once, into the keys volume:
# the scheduler reads the fleet key, each vehicle its own. A launch without a key file would make a
# local key of its own in each container, and every HELLO would be refused.
# tests/netns_s1.py (make test) runs the same split, with the discrete simulator, in network namespaces.
x-workspace: &workspace
  build:
    context: ..
    dockerfile: docker/Dockerfile
  image: warehouse
  entrypoint: ["/warehouse/docker/entrypoint.sh"]
  networks: [warehouse]

# Started only once the scheduler listens: by then the master is up and control.launch has set
# /use_sim_time, which a node reads once, as it starts.
x-vehicle: &vehicle
  <<: *workspace
  depends_on:
    control: {condition: service_healthy}
    simulator: {condition: service_started}
    keys: {condition: service_completed_successfully}
  volumes: ["keys:/keys:ro"]

services:
  keys:
    <<: *workspace
    command: ["bash", "-c", "cd /keys && { [ -e goto_fleet.key ] || rosrun goto_protocol goto_key new goto_fleet.key; }
              && for v in agv_1 agv_2 agv_3 agv_4; do [ -e $$v.key ] || rosrun goto_protocol goto_key derive goto_fleet.key $$v $$v.key || exit 1; done"]
    volumes: ["keys:/keys"]

  master:
    <<: *workspace
    command: ["roscore"]
    environment:
      ROS_HOSTNAME: master
    healthcheck:  # roslaunch gives up at once on a master it cannot reach
      test: ["CMD", "/warehouse/docker/entrypoint.sh", "rosparam", "get", "/run_id"]
      interval: 2s
      retries: 30

  control:   # map_processing, mission_planner, task_scheduler (GoTo server), warehouse_status
    <<: *workspace
    depends_on:
      master: {condition: service_healthy}
      keys: {condition: service_completed_successfully}
    command: ["roslaunch", "warehouse_bringup", "control.launch", "goto_address:=0.0.0.0", "port:=7373",
              "fleet_key_file:=/keys/goto_fleet.key"]
    volumes: ["keys:/keys:ro"]
    environment:
      ROS_MASTER_URI: http://master:11311
      ROS_HOSTNAME: control
    healthcheck:  # the scheduler listens on the GoTo port
      test: ["CMD", "/warehouse/docker/entrypoint.sh", "rosparam", "get", "/task_scheduler/bound_port"]
      interval: 2s
      retries: 60

  simulator: # ode_simulator: the physics world
    <<: *workspace
    depends_on:
      master: {condition: service_healthy}
    command: ["roslaunch", "ode_simulator", "ode_simulator.launch", "real_time_factor:=1", "laser:=false",
              "wait_for_controllers:=true", "max_control_lag_s:=0.1", "clock_rate_hz:=50"]  # EUR pallets, as control.launch's load
    environment:
      ROS_MASTER_URI: http://master:11311
      ROS_HOSTNAME: simulator

  agv_1:     # one vehicle: goto_bridge + agv_controller, as on its own computer, with its own key
    <<: *vehicle
    command: ["roslaunch", "vehicle_bringup", "vehicle.launch", "vehicle:=agv_1", "host:=control", "port:=7373",
              "key_file:=/keys/agv_1.key"]
    environment:
      ROS_MASTER_URI: http://master:11311
      ROS_HOSTNAME: agv_1

  agv_2:
    <<: *vehicle
    command: ["roslaunch", "vehicle_bringup", "vehicle.launch", "vehicle:=agv_2", "host:=control", "port:=7373",
              "key_file:=/keys/agv_2.key"]
    environment:
      ROS_MASTER_URI: http://master:11311
      ROS_HOSTNAME: agv_2

  agv_3:
    <<: *vehicle
    command: ["roslaunch", "vehicle_bringup", "vehicle.launch", "vehicle:=agv_3", "host:=control", "port:=7373",
              "key_file:=/keys/agv_3.key"]
    environment:
      ROS_MASTER_URI: http://master:11311
      ROS_HOSTNAME: agv_3

  agv_4:
    <<: *vehicle
    command: ["roslaunch", "vehicle_bringup", "vehicle.launch", "vehicle:=agv_4", "host:=control", "port:=7373",
              "key_file:=/keys/agv_4.key"]
    environment:
      ROS_MASTER_URI: http://master:11311
      ROS_HOSTNAME: agv_4

networks:
  warehouse: {}

volumes:
  keys: {}
