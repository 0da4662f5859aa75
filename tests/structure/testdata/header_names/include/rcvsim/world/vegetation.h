// Planted for the header-name test: vegetation.h shares its file name with another header.
#pragma once
