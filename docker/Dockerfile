# Vehicle / CI image: Debian bookworm with the stack's dependencies installed by the
# very script CI runs (scripts/install-deps), and the workspace built by scripts/build.
FROM debian:bookworm
COPY . /opt/landing
WORKDIR /opt/landing
RUN scripts/install-deps && scripts/build && rm -rf catkin_ws/build
COPY docker/entrypoint.sh /entrypoint.sh
ENTRYPOINT ["/entrypoint.sh"]
CMD ["bash"]
