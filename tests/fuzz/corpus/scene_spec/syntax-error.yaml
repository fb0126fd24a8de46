table: {height: 0.6
room: [
