# A sharded bake as a Kubernetes Indexed Job (README.md, "Sharded bakes"): pod I
# (its $JOB_COMPLETION_INDEX, 0 to 7) runs
# `affine-shaders bake SHADER --size SIZE --shard I/8 --out /bake`, which writes
# /bake/shards/SHADER/part-I-of-8 on the shared volume. A pod whose part is
# already there exits at once, so a retried pod or a re-run Job redoes only the
# shards that are missing.
#
#   kubectl apply -f deploy/k8s/bake-indexed-job.yaml
#   kubectl wait --for=condition=complete --timeout=24h job/bake-shards
#   kubectl apply -f deploy/k8s/merge-job.yaml      # then the five files are in /bake
#
# Needs: an image with the affine-shaders binary on its PATH (cargo build
# --release), and a PersistentVolumeClaim "bake" that every pod can mount
# (ReadWriteMany: NFS, CephFS, a cloud file store). Every shard of a bake needs
# the same flags; "8" in the command must equal `completions`.
apiVersion: batch/v1
kind: Job
metadata:
  name: bake-shards
spec:
  completionMode: Indexed
  completions: 8        # the shard count N
  parallelism: 4        # pods at once
  backoffLimit: 8       # retries over all the pods
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: affine-shaders:latest
          command: ["sh", "-c"]
          args:
            - exec affine-shaders bake wood --size 2048 --threads 2
              --shard "$JOB_COMPLETION_INDEX/8" --out /bake
          resources:
            requests: {cpu: "2", memory: 2Gi}
          volumeMounts:
            - {name: bake, mountPath: /bake}
      volumes:
        - name: bake
          persistentVolumeClaim: {claimName: bake}
