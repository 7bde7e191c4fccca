# A Fast DDS Discovery Server for the fleet: pods get no multicast between nodes, so every
# Momentum participant finds the others through this one (config/fastdds/discovery_client.xml,
# with the address below). Server id 0, the GUID prefix discovery_client.xml names.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: momentum-discovery
  labels: {app.kubernetes.io/name: momentum, app.kubernetes.io/component: discovery}
spec:
  replicas: 1
  selector:
    matchLabels: {app.kubernetes.io/name: momentum, app.kubernetes.io/component: discovery}
  template:
    metadata:
      labels: {app.kubernetes.io/name: momentum, app.kubernetes.io/component: discovery}
    spec:
      containers:
        - name: discovery
          image: localhost/momentum:latest
          command: ["fastdds", "discovery", "-i", "0", "-l", "0.0.0.0", "-p", "11811"]
          ports:
            - {name: dds-discovery, containerPort: 11811, protocol: UDP}
          resources:
            requests: {cpu: 50m, memory: 32Mi}
            limits: {memory: 128Mi}
---
apiVersion: v1
kind: Service
metadata:
  name: momentum-discovery
  labels: {app.kubernetes.io/name: momentum}
spec:
  selector: {app.kubernetes.io/name: momentum, app.kubernetes.io/component: discovery}
  # A fixed cluster address: Fast DDS takes the server's locator as an IP address, not a name.
  clusterIP: 10.96.118.11
  ports:
    - {name: dds-discovery, port: 11811, targetPort: 11811, protocol: UDP}
