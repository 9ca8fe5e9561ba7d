# raildyn service image. Layers: dependencies (rebuilt only when pyproject.toml changes), then
# the source; runs as an unprivileged user. Same image for the API and for workers:
#
#   docker build -t raildyn .
#   docker run -e RAILDYN_API_TOKEN="$(openssl rand -hex 16)" -p 8000:8000 -v raildyn:/data raildyn
#   docker run raildyn raildyn worker            # workers elsewhere (with a PostgreSQL URL)
#
# The API listens on 0.0.0.0, so it needs RAILDYN_API_TOKEN (16+ characters; clients send
# `Authorization: Bearer <token>`) or, on a trusted network only, `--allow-unauthenticated`.
# The worker pool defaults to the container's CPU quota (`--cpus`), not the host's cores.
# SQLite lives on the /data volume; set RAILDYN_DATABASE_URL=postgresql+psycopg://… to join a
# cluster (docker-compose.yml, docs/architecture.md).
FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 PYTHONUNBUFFERED=1 PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1
WORKDIR /opt/raildyn

# 1. Runtime dependencies only (no test extras), from pyproject.toml's [project] table.
COPY pyproject.toml ./
RUN python -c "import tomllib; print('\n'.join(tomllib.load(open('pyproject.toml', 'rb'))['project']['dependencies']))" \
        > requirements.txt \
    && pip install -r requirements.txt

# 2. The source, installed without touching the dependency layer.
COPY README.md alembic.ini ./
COPY solver ./solver
COPY app ./app
RUN pip install --no-deps . && rm -rf build *.egg-info

RUN useradd --create-home --uid 10001 raildyn && mkdir /data && chown raildyn /data
USER raildyn
ENV RAILDYN_DATABASE_URL=sqlite:////data/raildyn.db \
    NUMBA_CACHE_DIR=/home/raildyn/.cache/numba \
    MPLCONFIGDIR=/home/raildyn/.cache/matplotlib
# Compile the numba kernels into the image (about 1 min), not on the first request.
RUN python -m solver.warmup
VOLUME ["/data"]
EXPOSE 8000
HEALTHCHECK --interval=30s --timeout=5s --start-period=60s --retries=3 \
    CMD ["python", "-c", "import os, sys, urllib.request as u; t = os.environ.get('RAILDYN_API_TOKEN'); r = u.Request('http://127.0.0.1:8000/ready', headers={'Authorization': 'Bearer ' + t} if t else {}); sys.exit(0 if u.urlopen(r, timeout=4).status == 200 else 1)"]
CMD ["raildyn", "serve", "--host", "0.0.0.0", "--port", "8000"]
