point: "tcpÿ"
