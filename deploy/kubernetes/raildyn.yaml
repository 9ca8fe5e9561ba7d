# raildyn on Kubernetes: the migrate Job, the API Deployment + Service, and a Deployment of
# workers, all on one PostgreSQL (the queue's source of truth; not managed here).
# docs/architecture.md "Running beyond one machine" explains each piece.
#
#   kubectl create secret generic raildyn \
#     --from-literal=database-url='postgresql+psycopg://raildyn:PASSWORD@postgres:5432/raildyn' \
#     --from-literal=api-token="$(openssl rand -hex 16)"
#   kubectl apply -f deploy/kubernetes/raildyn.yaml
#   kubectl wait --for=condition=complete job/raildyn-migrate
#   kubectl scale deployment/raildyn-worker --replicas=50
#
# tests/service/test_deploy.py runs the commands below locally.
apiVersion: batch/v1
kind: Job
metadata:
  name: raildyn-migrate
spec:
  backoffLimit: 6  # the database may still be starting
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: migrate
          image: raildyn:latest
          command: ["raildyn", "db", "upgrade"]
          env:
            - name: RAILDYN_DATABASE_URL
              valueFrom: {secretKeyRef: {name: raildyn, key: database-url}}
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: raildyn-api
spec:
  replicas: 2
  selector:
    matchLabels: {app: raildyn-api}
  template:
    metadata:
      labels: {app: raildyn-api}
    spec:
      containers:
        - name: api
          image: raildyn:latest
          command: ["raildyn", "serve", "--host", "0.0.0.0", "--port", "8000",
                    "--workers", "0"]
          ports:
            - containerPort: 8000
          env:
            - name: RAILDYN_DATABASE_URL
              valueFrom: {secretKeyRef: {name: raildyn, key: database-url}}
            - name: RAILDYN_API_TOKEN
              valueFrom: {secretKeyRef: {name: raildyn, key: api-token}}
          livenessProbe:
            httpGet: {path: /health, port: 8000}
          resources:
            requests: {cpu: "1", memory: 512Mi}
---
apiVersion: v1
kind: Service
metadata:
  name: raildyn-api
spec:
  selector: {app: raildyn-api}
  ports:
    - port: 80
      targetPort: 8000
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: raildyn-worker
spec:
  replicas: 4
  selector:
    matchLabels: {app: raildyn-worker}
  template:
    metadata:
      labels: {app: raildyn-worker}
    spec:
      # SIGTERM gives the running job back to the queue at once (fenced); the grace period
      # only covers the release transaction.
      terminationGracePeriodSeconds: 30
      containers:
        - name: worker
          image: raildyn:latest
          # one worker process per CPU of the container's quota (app/cpus.py)
          command: ["raildyn", "worker"]
          env:
            - name: RAILDYN_DATABASE_URL
              valueFrom: {secretKeyRef: {name: raildyn, key: database-url}}
          resources:
            requests: {cpu: "2", memory: 2Gi}
            limits: {cpu: "2", memory: 2Gi}
