apiVersion: batch/v1
kind: Job
metadata:
  name: shot12-render
spec:
  completionMode: Indexed
  completions: 30          # 30 ranges x 48 frames = frames 0-1439 (one minute at 24 fps)
  parallelism: 10
  backoffLimit: 6          # a failed range is retried; its .partial files are overwritten
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: render
          image: registry.example.com/inkbetween:2026-12
          command: ["/bin/bash", "-c"]
          args:
            - |
              set -euo pipefail
              FIRST=$(( JOB_COMPLETION_INDEX * 48 ))
              LAST=$(( FIRST + 47 ))
              /inkbetween/scripts/render /shots/shot12.inkbetween.json \
                --out /shots/shot12/frames --format png --frames "$FIRST-$LAST" --size 1920x1080
          resources:
            requests: { cpu: "2", memory: 4Gi }
          volumeMounts:
            - { name: shots, mountPath: /shots }
      volumes:
        - name: shots
          persistentVolumeClaim: { claimName: shots }
