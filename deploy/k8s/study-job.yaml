# A pgame table study as a Kubernetes Indexed Job: 8 shards of Table I's envelope columns on
# situations 10000..109999, one pod per shard (JOB_COMPLETION_INDEX -> --shard I/8), writing
# below /data/study on a shared volume. A retried or evicted pod resumes its shard from the
# shard's episodes.csv. When the Job completes, deploy/k8s/merge-job.yaml merges the shards:
#
#   kubectl apply -f deploy/k8s/study-job.yaml
#   kubectl wait --for=condition=complete --timeout=24h job/pgame-study
#   kubectl apply -f deploy/k8s/merge-job.yaml
#   kubectl wait --for=condition=complete job/pgame-study-merge
#
# The image is deploy/Dockerfile's (`docker build -f deploy/Dockerfile -t pgame-study .`,
# pushed where the cluster pulls from). SHARDS must equal `completions`.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: pgame-study
spec:
  # Every shard's pod and the merge pod mount it; on a single-node cluster ReadWriteOnce
  # is enough.
  accessModes: ["ReadWriteMany"]
  resources:
    requests:
      storage: 2Gi
---
apiVersion: batch/v1
kind: Job
metadata:
  name: pgame-study
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  # Each shard is retried on its own (Kubernetes >= 1.29); a retry resumes it.
  backoffLimitPerIndex: 3
  podFailurePolicy:
    rules:
      # A preempted or evicted pod is not the shard's failure: retry without counting it.
      - action: Ignore
        onPodConditions:
          - type: DisruptionTarget
            status: "True"
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: pgame-study:latest
          imagePullPolicy: IfNotPresent
          command: ["pgame-shard"]
          args:
            - --table
            - "1"
            - --methods
            - finite_pfo_rss,continuous_pfo_rss
            - --envelope
            - params/scenarios/intersection_envelope.yaml
            - --first
            - "10000"
            - --episodes
            - "100000"
            - --seed
            - "1"
            - --jobs
            - "2"
          env:
            - name: SHARDS
              value: "8"
            - name: STUDY_OUT
              value: /data/study
          resources:
            requests:
              cpu: "2"
              memory: 1Gi
            limits:
              cpu: "2"
              memory: 2Gi
          volumeMounts:
            - name: study
              mountPath: /data
      volumes:
        - name: study
          persistentVolumeClaim:
            claimName: pgame-study
