# rotavg::render — placeholder until the render issue lands.
