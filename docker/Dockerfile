# The whole workspace on Debian bookworm, from the same package list as tools/setup.sh.
#   docker build -f docker/Dockerfile -t warehouse .
#   docker run --rm warehouse              # make run: the system on the default map and scenario
FROM debian:bookworm

WORKDIR /warehouse
COPY tools/apt-packages.txt tools/setup.sh tools/
RUN tools/setup.sh && rm -rf /var/lib/apt/lists/*

COPY . .
RUN make build

ENV PATH=/usr/bin:/bin:/usr/sbin:/sbin
CMD ["make", "run"]
