# SPDX-License-Identifier: GPL-2.0-or-later
# vservo on Debian 12 for those on another system (`make docker`): installs the Debian packages
# with `make deps`, builds, and runs the test suite (`make test`) while the image is built; the
# image holds the build. Without the course data (../shared/data) the real-data tests skip; to
# use it afterwards: docker run --rm -it -v /path/to/shared:/home/vservo/shared vservo
FROM debian:12

# make deps needs make itself; as root it calls apt-get without sudo.
RUN apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends make \
    && rm -rf /var/lib/apt/lists/*
RUN useradd --create-home vservo
WORKDIR /home/vservo/vservo
COPY --chown=vservo:vservo . .
RUN make deps && rm -rf /var/lib/apt/lists/*

# Build and test as an ordinary user: a test that expects a file to be refused must not run as root.
USER vservo
RUN make build
RUN make test

CMD ["bash"]
