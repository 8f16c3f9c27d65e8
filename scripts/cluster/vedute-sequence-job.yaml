# A Kubernetes Indexed Job rendering one camera path's frames, one shard a
# pod: each pod gets JOB_COMPLETION_INDEX (0..completions-1) from
# Kubernetes and passes --shard-count, which must equal `completions`.
#
#   kubectl create configmap vedute-path --from-file=fly.json=scripts/cluster/fly-through.json
#   kubectl apply -f scripts/cluster/vedute-sequence-job.yaml
#   kubectl wait --for=condition=complete job/vedute-sequence --timeout=2h
#   # then, in a pod that mounts the same volume (or where it is mounted):
#   vedute-capture --assemble /out/frames --out /out/city.mp4
#
# The image is scripts/cluster/Containerfile (build it and push it where the
# cluster pulls from; set `image:` below). The frames go to a
# ReadWriteMany volume every pod mounts (the claim `vedute-frames`, created
# by you). A pod that fails or is evicted is retried (backoffLimitPerIndex)
# and skips the frames already complete (backoffLimitPerIndex needs
# Kubernetes 1.29, or 1.28 with its feature gate; on older clusters drop it
# and set backoffLimit). On CPU-only nodes the image renders
# with lavapipe; on GPU nodes give the pods a GPU and the Vulkan ICD.
apiVersion: batch/v1
kind: Job
metadata:
  name: vedute-sequence
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimitPerIndex: 3
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: capture
          image: vedute:latest
          command: ["vedute-capture"]
          args: ["--camera-path", "/path/fly.json", "--out", "/out/frames/city_%05d.png",
                 "--shard-count", "4",
                 "--buildings", "10000", "--width", "1920", "--height", "1080"]
          resources:
            requests: {cpu: "2", memory: 4Gi}
          volumeMounts:
            - {name: path, mountPath: /path, readOnly: true}
            - {name: out, mountPath: /out}
      volumes:
        - name: path
          configMap: {name: vedute-path}
        - name: out
          persistentVolumeClaim: {claimName: vedute-frames}
