# simulator sources land here
