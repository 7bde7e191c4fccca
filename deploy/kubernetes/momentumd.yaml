# A pool of momentumd daemons on one DDS domain. Clients spread jobs by heartbeat load and move a
# dead daemon's job to another, so scale with `kubectl scale deployment/momentumd --replicas N`.
# Each pod plans one job at a time per worker; give it as many CPUs as workers.
apiVersion: v1
kind: ConfigMap
metadata:
  name: momentumd-config
  labels: {app.kubernetes.io/name: momentum}
data:
  momentumd.pbtxt: |
    model: "/opt/momentum/share/momentum/config/ballbot/model.pbtxt"
    domain: 0
    fastdds_profile: "/etc/momentum/discovery_client.xml"
    workers: 2
    queue_limit: 16
    default_time_budget: 10
    max_time_budget: 60
    log_level: "info"
    result_cache_size: 256
  # config/fastdds/discovery_client.xml with the discovery Service's cluster address, on UDP only:
  # pods do not share /dev/shm, and Fast DDS would pick shared memory for participants it takes to
  # be on one host (as with host networking).
  discovery_client.xml: |
    <?xml version="1.0" encoding="UTF-8" ?>
    <dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
      <profiles>
        <transport_descriptors>
          <transport_descriptor><transport_id>udp</transport_id><type>UDPv4</type></transport_descriptor>
        </transport_descriptors>
        <participant profile_name="momentum_discovery_client" is_default_profile="true">
          <rtps>
            <userTransports><transport_id>udp</transport_id></userTransports>
            <useBuiltinTransports>false</useBuiltinTransports>
            <builtin>
              <discovery_config>
                <discoveryProtocol>CLIENT</discoveryProtocol>
                <discoveryServersList>
                  <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                    <metatrafficUnicastLocatorList>
                      <locator><udpv4><address>10.96.118.11</address><port>11811</port></udpv4></locator>
                    </metatrafficUnicastLocatorList>
                  </RemoteServer>
                </discoveryServersList>
              </discovery_config>
            </builtin>
          </rtps>
        </participant>
      </profiles>
    </dds>
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: momentumd
  labels: {app.kubernetes.io/name: momentum, app.kubernetes.io/component: planner}
spec:
  replicas: 2
  selector:
    matchLabels: {app.kubernetes.io/name: momentum, app.kubernetes.io/component: planner}
  template:
    metadata:
      labels: {app.kubernetes.io/name: momentum, app.kubernetes.io/component: planner}
    spec:
      # SIGTERM: the daemon answers SHUTTING_DOWN, finishes or cancels its jobs with a status and
      # sends a last heartbeat; a job's time budget (10 s) fits in the grace period.
      terminationGracePeriodSeconds: 30
      securityContext: {runAsNonRoot: true}
      containers:
        - name: momentumd
          image: localhost/momentum:latest
          command: ["momentumd", "--config", "/etc/momentum/momentumd.pbtxt"]
          volumeMounts:
            - {name: config, mountPath: /etc/momentum, readOnly: true}
          resources:
            requests: {cpu: "2", memory: 256Mi}
            limits: {memory: 512Mi}
          # The image's HEALTHCHECK, as probes: the daemon answers a status request over DDS.
          readinessProbe:
            exec:
              command: ["sh", "-c", "momentum status --profile /etc/momentum/discovery_client.xml --timeout 5 | grep -q ' workers '"]
            initialDelaySeconds: 5
            periodSeconds: 10
            timeoutSeconds: 8
          livenessProbe:
            exec:
              command: ["sh", "-c", "momentum status --profile /etc/momentum/discovery_client.xml --timeout 5 | grep -q ' workers '"]
            initialDelaySeconds: 20
            periodSeconds: 30
            timeoutSeconds: 8
            failureThreshold: 3
      volumes:
        - name: config
          configMap: {name: momentumd-config}
