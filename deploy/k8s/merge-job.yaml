# The merge step of deploy/k8s/study-job.yaml: once every shard has completed, one pod joins
# /data/study/shard-* into /data/study/merged (table.md/csv/json, collisions.csv,
# episodes.csv, replays, manifest.json). It refuses shards of different commits, seeds or
# methods and missing or overlapping shards, naming them; running it again gives the same
# files.
#
#   kubectl wait --for=condition=complete --timeout=24h job/pgame-study
#   kubectl apply -f deploy/k8s/merge-job.yaml
apiVersion: batch/v1
kind: Job
metadata:
  name: pgame-study-merge
spec:
  backoffLimit: 1
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: pgame-study:latest
          imagePullPolicy: IfNotPresent
          command: ["sh", "-c", "pgame study merge /data/study/shard-* --out /data/study/merged"]
          resources:
            requests:
              cpu: "1"
              memory: 1Gi
          volumeMounts:
            - name: study
              mountPath: /data
      volumes:
        - name: study
          persistentVolumeClaim:
            claimName: pgame-study
