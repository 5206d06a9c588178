# The merge of the sharded bake of bake-indexed-job.yaml: apply it once that Job
# is complete (`kubectl wait --for=condition=complete job/bake-shards`). It writes
# the five files of the whole bake into /bake; with a part missing or of another
# bake it writes nothing and fails (exit code 2, the reason in its log).
apiVersion: batch/v1
kind: Job
metadata:
  name: bake-merge
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: affine-shaders:latest
          command: ["affine-shaders", "merge", "/bake"]
          volumeMounts:
            - {name: bake, mountPath: /bake}
      volumes:
        - name: bake
          persistentVolumeClaim: {claimName: bake}
