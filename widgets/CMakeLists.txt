# rotavg::widgets — placeholder until the desktop issue lands.
