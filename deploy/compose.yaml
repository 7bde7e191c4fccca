# The daemon and the controller with its simulated robot, on one host. Host networking: DDS
# discovery on loopback (config/fastdds/shm.xml). Build the image first (deploy/build-image.sh).
services:
  momentumd:
    image: localhost/momentum:latest
    network_mode: host
    ipc: host          # shared-memory transport between the containers
    environment:
      MOMENTUM_DOMAIN: "0"
    restart: unless-stopped
  controller:
    image: localhost/momentum:latest
    network_mode: host
    ipc: host
    entrypoint: ["momentum-controller", "serve", "--domain", "0"]
    healthcheck:
      disable: true
    restart: unless-stopped
    depends_on: [momentumd]
