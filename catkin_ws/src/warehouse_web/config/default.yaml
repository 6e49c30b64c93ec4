# warehouse_web: every parameter with its default.
address: "127.0.0.1"  # where the server listens; beyond loopback every request needs the token
port: 8080  # 0: a free one (printed, and set as ~bound_port)
token: ""  # required beyond loopback (Authorization: Bearer T, or ?token=T); empty there: a random one, printed
www_dir: ""  # the page's files; empty: the package's www/
rate_hz: 5.0  # state frames per second to every browser
max_body_bytes: 65536  # larger requests are refused (413)
max_clients: 32  # connections at once; more are refused (503)
alarm_limit: 100  # the latest alarms kept and sent
service_wait_s: 1.0  # s an order or a service change waits for the planner's service to be there
