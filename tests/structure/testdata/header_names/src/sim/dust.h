// Planted for the header-name test: dust.h shares its file name with another header.
#pragma once
